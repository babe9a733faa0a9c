/**
 * CST 1.6's attention classes ({@code br.unicamp.cst.attention}) on this library's core, with
 * CST's class names, constructors, fields, memory names and update rules:
 * {@link io.github.conaim.cst.attention.FeatMapCodelet},
 * {@link io.github.conaim.cst.attention.BottomUpFM}, {@link io.github.conaim.cst.attention.TopDownFM},
 * {@link io.github.conaim.cst.attention.CombFeatMapCodelet} and {@link io.github.conaim.cst.attention.CFM}.
 * Attention code written against CST ports by changing its imports (CST's core to
 * {@code io.github.conaim.core}, {@code br.unicamp.cst.attention} to this package). Maps are
 * CST's: lists of floats, one row per run.
 *
 * <p>Between CST's maps and this library's {@link io.github.conaim.sensory.TimedMap}s:
 * {@link io.github.conaim.cst.attention.CFM} reads {@code TimedMap} feature maps (and
 * {@code double[]} weights, as the Pioneer pathway's weights memory holds);
 * {@link io.github.conaim.cst.attention.RowToTimedMapCodelet} turns a CST map into a
 * {@code TimedMap} for {@link io.github.conaim.attention.SalienceMapCodelet}, winner-takes-all and
 * inhibition of return; {@link io.github.conaim.cst.attention.CstMaps} converts either way.
 *
 * <h2>CST behaviours that are hazards: kept by default, logged once at WARN, with a switch</h2>
 * <ul>
 *   <li>{@code print_to_file} (CST's constructor switch) appends a line per run to
 *       {@code tests/bottomUpFM.txt}, {@code tests/topDownFM.txt}, {@code tests/CFM.txt} and
 *       {@code tests/winnerType.txt} under the working directory, in CST's format; pass
 *       {@code false} not to write files;</li>
 *   <li>{@code debug} (CST's constructor switch) logs the inputs and rows, at INFO through
 *       SLF4J (CST: {@code java.util.logging});</li>
 *   <li>each threaded run starts with CST's pause: 50 ms ({@code BottomUpFM}), 300 ms
 *       ({@code TopDownFM}, {@code CFM}); {@code setStrict(true)} removes it. A stepped mind
 *       never pauses;</li>
 *   <li>the time window an output memory held (a list of rows, or an empty list, as a user sets
 *       it up before the first run) is changed in place: the new row is appended to it, its
 *       first row dropped when it holds {@code timeWin}; and {@code CFM} appends its row of types
 *       to the window {@code TYPE} holds without writing {@code TYPE}. Readers on other threads
 *       may see these lists change. {@code setStrict(true)} leaves the previous lists alone, and
 *       writes {@code TYPE} a new list each run.</li>
 * </ul>
 *
 * <h2>Where these classes differ from CST, and why</h2>
 * <ul>
 *   <li>bad input gets one {@link java.lang.IllegalStateException} (at run time) or
 *       {@link java.lang.IllegalArgumentException} (at construction) naming the memory and the
 *       size, where CST throws a {@code NullPointerException}, a {@code ClassCastException} or an
 *       {@code IndexOutOfBoundsException}: a missing input or output memory, an input longer
 *       than {@code resolution² × qdn}, a feature map row shorter than the combined map, fewer
 *       weights than feature maps, a goal of another length than {@code qdn};</li>
 *   <li>a feature map reads, besides CST's list of floats, a {@code float[]}, a
 *       {@code double[]} or a CST sensor buffer (its newest reading), and {@code CFM} reads,
 *       besides CST's list of rows, one row (what CST's own feature maps publish, which CST's
 *       {@code CFM} cannot read), a {@code TimedMap} or arrays;</li>
 *   <li>a row that an earlier run published is never changed: CST appends the next run's row to
 *       it (the memory holds a row after the first run, and CST treats it as the time window),
 *       so that a reader holding it, on another thread, would see it grow by a nested list;</li>
 *   <li>{@code CombFeatMapCodelet.feature_maps} is refilled at each access (CST's grows by the
 *       feature maps at every threaded run, and reads only its first ones), and
 *       {@code TopDownFM} keeps one image per channel (CST's list of them grows by {@code qdn}
 *       images at every run, and reads only its first ones);</li>
 *   <li>the {@code steps} counters are {@code volatile}, so that another thread sees them
 *       change.</li>
 * </ul>
 */
package io.github.conaim.cst.attention;
