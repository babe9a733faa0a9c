package io.github.conaim.experiment;

import io.github.conaim.learning.ActionSet;
import io.github.conaim.learning.StateMode;
import java.util.List;
import java.util.Locale;

/**
 * The thesis's six learning experiments (§7.5, SPEC §7): scene, agent and state modes.
 * EXP01–EXP03 run in the static scene, EXP04–EXP06 in the dynamic one with a Braitenberg robot.
 */
public enum ExperimentId {
    /** Non-attentive agent exploring the static scene over its sonars. */
    EXP01("static", Agent.NON_ATTENTIVE, List.of(StateMode.SONAR), ActionSet.NON_ATTENTIVE),
    /** Attentive agent that may rotate towards the winner, static scene. */
    EXP02("static", Agent.GO_TO_SALIENCE, attentiveModes(), ActionSet.GO_TO_SALIENCE),
    /** Attentive agent that may rotate away from the winner, static scene. */
    EXP03("static", Agent.KEEP_AWAY, attentiveModes(), ActionSet.KEEP_AWAY),
    /** As EXP01 in the dynamic scene. */
    EXP04("dynamic", Agent.NON_ATTENTIVE, List.of(StateMode.SONAR), ActionSet.NON_ATTENTIVE),
    /** As EXP02 in the dynamic scene. */
    EXP05("dynamic", Agent.GO_TO_SALIENCE, attentiveModes(), ActionSet.GO_TO_SALIENCE),
    /** As EXP03 in the dynamic scene. */
    EXP06("dynamic", Agent.KEEP_AWAY, attentiveModes(), ActionSet.KEEP_AWAY);

    /** The kinds of agent of SPEC §7. */
    public enum Agent {
        /** No attention: the sonars are its whole world. */
        NON_ATTENTIVE,
        /** Attentive, rewarded for exploring, may turn towards the salient. */
        GO_TO_SALIENCE,
        /** Attentive, rewarded for exploring, may turn away from the salient. */
        KEEP_AWAY
    }

    private final String scene;
    private final Agent agent;
    private final List<StateMode> modes;
    private final ActionSet actions;

    ExperimentId(String scene, Agent agent, List<StateMode> modes, ActionSet actions) {
        this.scene = scene;
        this.agent = agent;
        this.modes = modes;
        this.actions = actions;
    }

    private static List<StateMode> attentiveModes() {
        return List.of(StateMode.SALIENCE, StateMode.SONAR, StateMode.SALIENCE_SONAR);
    }

    /** @return the scene's name under {@code scenes/} */
    public String scene() {
        return scene;
    }

    /** @return the agent kind */
    public Agent agent() {
        return agent;
    }

    /** @return whether the agent runs the attention pathway */
    public boolean attentive() {
        return agent != Agent.NON_ATTENTIVE;
    }

    /** @return the state modes this experiment is run with */
    public List<StateMode> modes() {
        return modes;
    }

    /** @return the actions the learner chooses from */
    public ActionSet actions() {
        return actions;
    }

    /** @return the non-attentive experiment of the same scene, the thesis's baseline column */
    public ExperimentId baseline() {
        return scene.equals("static") ? EXP01 : EXP04;
    }

    /**
     * Parses {@code "EXP02"}, {@code "exp2"} or {@code "2"}.
     *
     * @throws IllegalArgumentException naming the known ids
     */
    public static ExperimentId parse(String text) {
        String t = text.trim().toUpperCase(Locale.ROOT).replace("EXP", "");
        try {
            int n = Integer.parseInt(t);
            if (n >= 1 && n <= values().length) {
                return values()[n - 1];
            }
        } catch (NumberFormatException ignored) {
            // fall through to the error
        }
        throw new IllegalArgumentException("unknown experiment '" + text + "'; known: EXP01..EXP06");
    }
}
