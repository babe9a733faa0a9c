/**
 * The six-step methodology of experiment design of the thesis's Fig. 5.1 (§5.1), and the thesis's
 * experiments declared with it.
 *
 * <p>An {@link io.github.conaim.piaget.design.ExperimentDesign} holds the steps: the
 * {@link io.github.conaim.piaget.design.Purpose} linked to catalog rows, the
 * {@link io.github.conaim.piaget.design.RoboticsEquivalent}, the
 * {@link io.github.conaim.piaget.design.ConaimModule}s involved, the
 * {@link io.github.conaim.piaget.design.TemporalCourse}, the
 * {@link io.github.conaim.piaget.design.Deployment} that builds a CST
 * {@link io.github.conaim.core.Mind}, and the
 * {@link io.github.conaim.piaget.design.EvaluationCriterion}s. A
 * {@link io.github.conaim.piaget.design.MindGraph} reads any mind's codelet/memory graph;
 * {@link io.github.conaim.piaget.design.CourseComparison} checks it against the course;
 * {@link io.github.conaim.app.designdoc.MindGraphDot} and
 * {@link io.github.conaim.app.designdoc.MindGraphPng} draw it.
 * {@link io.github.conaim.piaget.design.ThesisDesigns} declares the §6.6 validation and
 * EXP01-EXP06; {@link io.github.conaim.piaget.design.DesignRegistry} holds them and lets the
 * experiment package swap the declared structures for real wiring
 * ({@link io.github.conaim.piaget.design.DeploymentProvider}).
 */
package io.github.conaim.piaget.design;
