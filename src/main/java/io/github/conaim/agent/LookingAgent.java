package io.github.conaim.agent;

import io.github.conaim.attention.pioneer.AttentionPathway;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.core.Mind;
import io.github.conaim.learning.LearnerCodelet;
import java.util.Objects;

/**
 * A mind that only looks: the senses and the CONAIM bottom-up pathway, and a motor that applies
 * fixed wheel speeds. It is the robot of the attentional validation (thesis §6.6, Fig. 6.7), made
 * by {@link LearningAgent.Builder#buildLooking}. Step it as any agent: {@code mind().step()},
 * then the body.
 */
public final class LookingAgent implements EpisodicAgent {

    private final Mind mind;
    private final AttentionPathway attention;
    private final MemoryObject wheels;

    LookingAgent(Mind mind, AttentionPathway attention, MemoryObject wheels) {
        this.mind = Objects.requireNonNull(mind, "mind");
        this.attention = Objects.requireNonNull(attention, "attention");
        this.wheels = Objects.requireNonNull(wheels, "wheels");
    }

    /** @return the stepped mind */
    @Override
    public Mind mind() {
        return mind;
    }

    /** @return the attention pathway's handles */
    public AttentionPathway attention() {
        return attention;
    }

    /** @return the memory of the fixed wheel speeds {left, right}, rad/s */
    public MemoryObject wheels() {
        return wheels;
    }

    /** @return null: a looking agent does not learn */
    @Override
    public LearnerCodelet learner() {
        return null;
    }

    /** Forgets the pathway's buffers and winners, as before the first cycle. */
    @Override
    public void resetPerception() {
        attention.reset();
    }
}
