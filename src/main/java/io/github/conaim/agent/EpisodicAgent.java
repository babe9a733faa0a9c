package io.github.conaim.agent;

import io.github.conaim.core.Mind;
import io.github.conaim.learning.LearnerCodelet;

/**
 * What {@link Episode} needs of an agent: a stepped mind with a {@link LearnerCodelet} in it, and
 * perception that can be forgotten between episodes. {@link LearningAgent} is one; a custom mind
 * with a learner implements it in three lines.
 */
public interface EpisodicAgent {

    /** @return the stepped mind */
    Mind mind();

    /** @return the learner codelet of that mind, or null for a mind that does not learn */
    LearnerCodelet learner();

    /** Forgets what perception holds from the last episode (buffers, winners); called before each. */
    void resetPerception();
}
