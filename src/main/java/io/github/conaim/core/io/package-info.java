/**
 * File writing shared by the library: {@link io.github.conaim.core.io.AtomicFiles} writes a file
 * through a temporary file and a rename, so a reader never sees a half-written one.
 */
package io.github.conaim.core.io;
