/**
 * CST 1.6's sensory class {@link io.github.conaim.cst.sensory.SensorBufferCodelet}
 * ({@code br.unicamp.cst.sensory.SensorBufferCodelet}) on this library's core, with CST's
 * constructor, memory names and update rule: a list of deep copies of the sensor memory object,
 * the oldest dropped when it is full.
 *
 * <h2>CST behaviours that are hazards: kept by default, logged once at WARN, with a switch</h2>
 * <ul>
 *   <li>the list the buffer memory holds is changed in place (a caller's {@code ArrayList} is
 *       not thread-safe); {@code setStrict(true)} publishes a new list each run;</li>
 *   <li>each threaded run starts with CST's 10 ms pause; {@code setStrict(true)} removes it.
 *       A stepped mind never pauses.</li>
 * </ul>
 *
 * <h2>Where this class differs from CST, and why</h2>
 * <ul>
 *   <li>a missing sensor or buffer memory, a buffer memory holding something else than a list,
 *       and a reading that is not {@link java.io.Serializable} each get one
 *       {@link java.lang.IllegalStateException} naming the memory (CST buffers a null, or
 *       throws a {@code NullPointerException});</li>
 *   <li>a buffer memory that holds nothing gets a new list (CST throws).</li>
 * </ul>
 *
 * <p>This library's own sensory memory, on {@link io.github.conaim.sensory.TimedMap}s and typed
 * snapshots, is {@link io.github.conaim.sensory.SensorBufferCodelet}.
 */
package io.github.conaim.cst.sensory;
