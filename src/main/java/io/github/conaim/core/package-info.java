/**
 * The CST-compatible core (SPEC §2): {@link io.github.conaim.core.Memory},
 * {@link io.github.conaim.core.MemoryObject}, {@link io.github.conaim.core.MemoryContainer},
 * {@link io.github.conaim.core.Codelet}, {@link io.github.conaim.core.CodeRack},
 * {@link io.github.conaim.core.RawMemory}, {@link io.github.conaim.core.Mind},
 * {@link io.github.conaim.core.Coalition}, {@link io.github.conaim.core.MemoryBuffer} and
 * {@link io.github.conaim.core.CodeletContainer}, with the names and semantics of CST 1.6
 * ({@code br.unicamp.cst.core.entities}), plus a deterministic stepped mode on a
 * {@link io.github.conaim.core.SimulatedClock}.
 *
 * <p>CST application code ports by changing its imports: the public and protected members of
 * CST's core entities are here, including a codelet's protected fields ({@code activation},
 * {@code threshold}, {@code inputs}, {@code outputs}, {@code broadcast}, {@code loop},
 * {@code isMemoryObserver}, {@code timeStep}, {@code name}) and a mind's ({@code rawMemory},
 * {@code codeRack}).
 *
 * <h2>CST behaviours that are hazards: kept by default, logged, with a strict switch</h2>
 * <ul>
 *   <li>{@code Codelet.setInputs}, {@code setOutputs}, {@code setBroadcast} store the caller's
 *       list itself (later changes to it are changes to the codelet, and it is not thread-safe
 *       unless the caller's list is) and accept null, which counts as an empty list and is logged
 *       at WARN once per codelet. {@code Codelet.setStrict(true)} rejects null and copies the
 *       list into a thread-safe list of the codelet's own. A codelet's default lists, and a
 *       {@code CodeletContainer}'s, are thread-safe.</li>
 *   <li>{@code MemoryContainer.setI(info, index)}, {@code setI(info, evaluation, index)} and
 *       {@code setEvaluation(evaluation, index)} ignore an index past the last memory (WARN
 *       once per container, then DEBUG); {@code MemoryContainer.setStrict(true)} makes them throw
 *       {@link java.lang.IndexOutOfBoundsException}. A negative index throws in both modes, as
 *       CST's list does.</li>
 *   <li>{@code Mind.registerMemory(name, group)} with a name no memory has registers nothing
 *       (WARN); {@code Mind.setStrict(true)} makes it throw
 *       {@link java.lang.IllegalArgumentException}.</li>
 * </ul>
 *
 * <h2>Where this core differs from CST, and why</h2>
 * <ul>
 *   <li>a publish-subscribe codelet runs on its own thread (threaded mode) or in the cycle's
 *       order (stepped mode), not inside the writer's {@code setI}: running codelet code in the
 *       writer's thread would make a stepped run depend on who writes first. Its
 *       {@code start()} does start a thread (CST starts none for it). Threaded, CST's trigger is
 *       kept: every write to an observed memory is one run of the observer, in the order of the
 *       writes, none merged, and writes made before {@code start()} are served once it starts
 *       (CST runs them at once); but {@code setI} returns before the run, where CST's returns
 *       after it. Stepped, the mode stays deterministic: the observer runs in its cycle phase,
 *       once for all the writes since its last run (in the writer's cycle if it comes later in
 *       the cycle's order, else in the next);</li>
 *   <li>{@code setEnabled(false)} stops a codelet from being run (CST's loop ignores the flag). A
 *       {@code (type, index)} lookup that misses clears the flag and skips the next run as in
 *       CST, but the codelet is still run so that the lookup is retried, and a hit enables it
 *       again only if a miss had disabled it;</li>
 *   <li>{@code Codelet.stop()} clears the loop flag as CST, and {@code start()} sets it again, so
 *       that a stopped codelet can be restarted;</li>
 *   <li>profiling is a flag only ({@code setProfiling}/{@code isProfiling}): no profile files are
 *       written, and {@code setCodeletProfiler} and the REST memories are not provided;</li>
 *   <li>the MAX/MIN tie choice and the stable policies' choice are kept until the next write
 *       through the container, as CST; a kept tie choice that a member's own setter took out of
 *       the tie is redrawn among the tied (CST would index past its list);</li>
 *   <li>a failing codelet in threaded mode is caught, counted exactly
 *       ({@code getFailureCount}) and logged rate-limited: the first failure with its stack
 *       trace, then at most one summary line per second (CST logs each failure);</li>
 *   <li>{@code Mind.shutDown()} and {@code CodeRack.shutDown()} wait at most a second for the
 *       codelet threads, answer whether they all ended, and keep the codelets and memories;
 *       group lists, {@code getAllCodelets()}, {@code getAllMemoryObjects()} and
 *       {@code MemoryContainer.getAllMemories()} are copies (CST hands out its own lists),
 *       except a codelet's input, output and broadcast lists, which are live as in CST;</li>
 *   <li>registering a codelet or memory in a group that does not exist creates the group;
 *       {@code Mind.getCodeletGroups()} and {@code getMemoryGroups()} answer read-only
 *       {@code Map<String, List<...>>} copies (CST: its own {@code ConcurrentHashMap<String, ArrayList>}),
 *       and {@code shutDown()} answers a boolean (CST: void);</li>
 *   <li>null evaluations count as 0 in a container's choice (CST throws), and a container's
 *       observers also observe memories added later;</li>
 *   <li>the library never prints, except where CST's API is defined to print
 *       ({@code RawMemory.printContent()}, {@code MemoryBuffer.printStatus()}).</li>
 * </ul>
 */
package io.github.conaim.core;
