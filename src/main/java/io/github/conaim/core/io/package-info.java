/**
 * Input and output shared by the library: {@link io.github.conaim.core.io.AtomicFiles} writes a
 * file through a temporary file and a rename, so a reader never sees a half-written one;
 * {@link io.github.conaim.core.io.TextFiles} reads strict UTF-8 and names the first byte that is
 * not; {@link io.github.conaim.core.io.Range} holds the valid range of every physical and size
 * input; {@link io.github.conaim.core.io.MemoryBudget} refuses an allocation the JVM cannot make;
 * {@link io.github.conaim.core.io.JsonMessages} cleans Jackson's messages; and
 * {@link io.github.conaim.core.io.Digests} computes the SHA-256 digests that checkpoints carry.
 */
package io.github.conaim.core.io;
