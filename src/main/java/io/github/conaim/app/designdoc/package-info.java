/**
 * Renders the designs of {@code io.github.conaim.piaget.design} for people: the six steps as text
 * ({@link io.github.conaim.app.designdoc.DesignText}), the codelet/memory graph as Graphviz DOT
 * ({@link io.github.conaim.app.designdoc.MindGraphDot}) or as a PNG (and SVG) drawn with Java2D
 * ({@link io.github.conaim.app.designdoc.MindGraphPng}, laid out by
 * {@link io.github.conaim.app.designdoc.GraphLayout}, which runs Eclipse ELK's layered algorithm
 * with orthogonal edge routing: an optional dependency, like XChart), and the generated section of
 * {@code docs/methodology.md} ({@link io.github.conaim.app.designdoc.MethodologyDoc}). Start with
 * {@link io.github.conaim.app.designdoc.DesignText}; {@code conaim design} is its command line.
 */
package io.github.conaim.app.designdoc;
