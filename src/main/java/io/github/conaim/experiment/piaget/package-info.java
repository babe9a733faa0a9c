/**
 * The Piagetian experiments beyond the thesis (Tables 5.1–5.2): TOUCH, SOUND and TRACK
 * ({@link io.github.conaim.experiment.piaget.PiagetExperiment}, start here), each condition run with
 * a random, a reflex and a learning agent ({@link io.github.conaim.experiment.piaget.PiagetRun},
 * {@link io.github.conaim.experiment.piaget.PiagetAgent}) and stored as JSON
 * ({@link io.github.conaim.experiment.piaget.PiagetResults}).
 */
package io.github.conaim.experiment.piaget;
