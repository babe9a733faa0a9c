/**
 * Live Swing windows over a world, in real time: {@link io.github.conaim.sim.view.LiveViewer}
 * (start here: drive the attentive robot by keys or by Braitenberg) and the window loop it shares
 * with the demo, {@link io.github.conaim.sim.view.SimulationWindow}. Not used by the experiments,
 * which run on simulated time only.
 */
package io.github.conaim.sim.view;
