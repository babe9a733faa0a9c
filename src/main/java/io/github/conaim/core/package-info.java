/**
 * The CST-compatible core (SPEC §2): {@link io.github.conaim.core.Memory},
 * {@link io.github.conaim.core.MemoryObject}, {@link io.github.conaim.core.MemoryContainer},
 * {@link io.github.conaim.core.Codelet}, {@link io.github.conaim.core.CodeRack},
 * {@link io.github.conaim.core.RawMemory} and {@link io.github.conaim.core.Mind}, with the names
 * and semantics of CST 1.6 ({@code br.unicamp.cst.core.entities}), plus a deterministic stepped
 * mode on a {@link io.github.conaim.core.SimulatedClock}.
 *
 * <p>CST application code ports by changing its imports. Where this core differs from CST:
 * <ul>
 *   <li>codelet state is reached through methods only (CST's protected fields such as
 *       {@code inputs} or {@code activation} are not exposed), and a codelet is not a
 *       {@code Runnable}; profiling and REST memories are not provided;</li>
 *   <li>a publish-subscribe codelet runs on its own thread (threaded mode) or in the cycle's order
 *       (stepped mode), not inside the writer's {@code setI};</li>
 *   <li>a missing memory looked up with {@code getInput(type, index)} or
 *       {@code getOutput(type, index)} in {@code accessMemoryObjects()} skips that run as in CST,
 *       but leaves the codelet's enabled flag alone;</li>
 *   <li>the stable container policies redraw when the memberships or evaluations change, not at
 *       every write;</li>
 *   <li>{@code Mind.shutDown()} waits at most a second for the codelet threads, answers whether
 *       they all ended, and keeps the memories; group and memory lists handed out are copies,
 *       except a codelet's input, output and broadcast lists, which are live as in CST;</li>
 *   <li>bad arguments fail fast: an index out of range in a container write, a memory group
 *       registered by a name no memory has.</li>
 * </ul>
 */
package io.github.conaim.core;
