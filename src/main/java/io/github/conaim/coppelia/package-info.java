/**
 * The thesis's own simulator: the Pioneer P3-DX in CoppeliaSim (formerly V-REP) as a body of the
 * mind, over CoppeliaSim's ZeroMQ remote API. {@link io.github.conaim.coppelia.RemoteApi} is a
 * client of the remote API's protocol 2 (CoppeliaSim 4.6+); {@link io.github.conaim.coppelia.CoppeliaSimBody}
 * puts the robot behind the capabilities of {@code io.github.conaim.robot}. Needs the optional
 * JeroMQ and Jackson CBOR libraries ({@link io.github.conaim.coppelia.CoppeliaLibraries}). See
 * {@code docs/coppeliasim.md}.
 */
package io.github.conaim.coppelia;
