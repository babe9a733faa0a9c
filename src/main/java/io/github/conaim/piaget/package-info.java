/**
 * The Piagetian sensorimotor experiments of the thesis's Chapter 5 (hypothesis H1).
 *
 * <p>{@link io.github.conaim.piaget.PiagetCatalog} holds every activity row of Tables 5.1-5.11 as
 * {@link io.github.conaim.piaget.CatalogEntry} values, loaded from the bundled resource
 * {@code catalog.json} (or a file), validated, and queryable by
 * {@link io.github.conaim.piaget.Ability}, sensorimotor substage and sensor.
 * {@link io.github.conaim.piaget.CatalogMarkdown} renders it as {@code docs/piaget-catalog.md}.
 *
 * <p>The subpackage {@code design} holds the six-step design methodology of Fig. 5.1 and the
 * thesis's experiments declared with it ({@code docs/methodology.md}).
 */
package io.github.conaim.piaget;
