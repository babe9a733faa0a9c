package io.github.conaim.piaget.design;

/**
 * The modules of CONAIM (thesis §3.2.1, Figs. 3.1-3.2) and of its CST deployment with learning
 * (§7.3-7.4, Figs. 7.1-7.2) that an experiment design can involve (step 3 of Fig. 5.1). Each keeps
 * the thesis's wording, the part of the model it belongs to and where the thesis names it.
 */
public enum ConaimModule {
    /** The body's sensors and the codelets that read them (§6.5: Get Sonar/Get Laser Codelets). */
    SENSORS("Sensors", Subsystem.BODY, "§3.2.1, §7.3"),
    /** Buffers of recent sensor readings (§6.1: "a limited quantity of them is stored in Buffers forming the Sensory Memory"). */
    SENSORY_MEMORY("Sensory Memory", Subsystem.ATTENTIONAL, "§3.2.1, §6.1"),
    /** Bottom-up feature maps computed from the sensory memory (§6.4: direction and distance). */
    FEATURE_MAPS("Feature Maps", Subsystem.ATTENTIONAL, "§3.2.1, §6.4"),
    /** The weights of the feature maps in the combined map (§6.1: WeigthMO; §7.3: "all have the same importance"). */
    FEATURE_WEIGHTS("Feature map weights", Subsystem.ATTENTIONAL, "§3.2.1, §7.3"),
    /** The weighted sum of the feature maps. */
    COMBINED_FEATURE_MAP("Combined Feature Map", Subsystem.ATTENTIONAL, "§3.2.1, §6.1"),
    /** The combined map multiplied point to point by the attentional map. */
    SALIENCE_MAP("Salience Map", Subsystem.ATTENTIONAL, "§3.2.1, §6.1"),
    /** The map of excitation and inhibition of return of the winners. */
    ATTENTIONAL_MAP("Attentional Map", Subsystem.ATTENTIONAL, "§3.2.1, §6.1"),
    /** Winner-takes-all selection of the attentional focus and the update of the attentional map. */
    DECISION_MAKING("Decision-Making", Subsystem.COGNITIVE, "§3.2.1, §6.1, §7.3"),
    /** Short-term memory fed by the attentional system (salience map, winners, the current action). */
    WORKING_MEMORY("Working Memory", Subsystem.COGNITIVE, "§3.2.1, §7.3"),
    /** Long-term memory of specific events. */
    EPISODIC_MEMORY("Episodic Memory", Subsystem.COGNITIVE, "§3.2.1"),
    /** Long-term memory of general facts. */
    SEMANTIC_MEMORY("Semantic Memory", Subsystem.COGNITIVE, "§3.2.1"),
    /** Long-term memory of how to do things: here the learned action values (§3.1, §7.3). */
    PROCEDURAL_MEMORY("Procedural Memory", Subsystem.COGNITIVE, "§3.1, §3.2.1, §7.3"),
    /** Motivation and emotions, fed by the working memory. */
    MOTIVATION_AND_EMOTIONS("Motivation and emotions", Subsystem.COGNITIVE, "§3.2.1"),
    /** Goals, evaluator, evaluation state, task, volition, individuality. */
    EVALUATION("Evaluation components", Subsystem.COGNITIVE, "§3.2.1"),
    /** The Learner Codelet running Q-learning over the attentional space (§7.4). */
    LEARNER("Learner", Subsystem.COGNITIVE, "§7.4"),
    /** The behavioural codelets, one per action, writing wheel speeds (§7.4, Fig. 7.3). */
    BEHAVIOURS("Behavioural codelets", Subsystem.COGNITIVE, "§7.4"),
    /** The WheelsContainer: subsumption among the behaviours' commands, CST's motor memory (§7.4). */
    MOTOR_MEMORY("Motor Memory", Subsystem.COGNITIVE, "§7.4"),
    /** The wheels and the Motor Codelet that drives them. */
    ACTUATORS("Actuators", Subsystem.BODY, "§7.2, §7.3");

    /** Which part of CONAIM a module belongs to (§3.2.1: an attentional and a cognitive system). */
    public enum Subsystem {
        /** The sensors and actuators the agent has. */
        BODY,
        /** CONAIM's attentional system (Fig. 3.2). */
        ATTENTIONAL,
        /** CONAIM's cognitive system. */
        COGNITIVE
    }

    private final String thesisName;
    private final Subsystem subsystem;
    private final String sections;

    ConaimModule(String thesisName, Subsystem subsystem, String sections) {
        this.thesisName = thesisName;
        this.subsystem = subsystem;
        this.sections = sections;
    }

    /** @return the thesis's name for the module */
    public String thesisName() {
        return thesisName;
    }

    /** @return the part of CONAIM it belongs to */
    public Subsystem subsystem() {
        return subsystem;
    }

    /** @return the thesis sections that name it */
    public String sections() {
        return sections;
    }
}
