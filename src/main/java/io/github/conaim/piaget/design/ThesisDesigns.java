package io.github.conaim.piaget.design;

import static io.github.conaim.core.CyclePhase.ATTENTION;
import static io.github.conaim.core.CyclePhase.BEHAVIOR;
import static io.github.conaim.core.CyclePhase.LEARNING;
import static io.github.conaim.core.CyclePhase.MOTOR;
import static io.github.conaim.core.CyclePhase.PERCEPTION;
import static io.github.conaim.core.CyclePhase.SENSING;
import static io.github.conaim.piaget.design.Comparison.EQ;
import static io.github.conaim.piaget.design.Comparison.GE;
import static io.github.conaim.piaget.design.Comparison.GT;
import static io.github.conaim.piaget.design.Comparison.LE;
import static io.github.conaim.piaget.design.ConaimModule.ACTUATORS;
import static io.github.conaim.piaget.design.ConaimModule.ATTENTIONAL_MAP;
import static io.github.conaim.piaget.design.ConaimModule.BEHAVIOURS;
import static io.github.conaim.piaget.design.ConaimModule.COMBINED_FEATURE_MAP;
import static io.github.conaim.piaget.design.ConaimModule.DECISION_MAKING;
import static io.github.conaim.piaget.design.ConaimModule.FEATURE_MAPS;
import static io.github.conaim.piaget.design.ConaimModule.FEATURE_WEIGHTS;
import static io.github.conaim.piaget.design.ConaimModule.LEARNER;
import static io.github.conaim.piaget.design.ConaimModule.MOTOR_MEMORY;
import static io.github.conaim.piaget.design.ConaimModule.PROCEDURAL_MEMORY;
import static io.github.conaim.piaget.design.ConaimModule.SALIENCE_MAP;
import static io.github.conaim.piaget.design.ConaimModule.SENSORS;
import static io.github.conaim.piaget.design.ConaimModule.SENSORY_MEMORY;
import static io.github.conaim.piaget.design.ConaimModule.WORKING_MEMORY;

import io.github.conaim.attention.pioneer.AttentionPathway;
import io.github.conaim.behavior.WheelsContainer;
import io.github.conaim.learning.LearnerCodelet;
import io.github.conaim.robot.codelets.GetLaserCodelet;
import io.github.conaim.robot.codelets.GetSonarCodelet;
import io.github.conaim.robot.codelets.GroundTruthCodelet;
import java.util.ArrayList;
import java.util.List;

/**
 * The thesis's experiments declared with the six-step methodology: the attentional modules
 * validation of §6.6 ({@value #VALIDATION}) and the learning experiments EXP01-EXP06 of §7.5. All
 * follow the purpose of §7.1, the ability "Search for touch and sound source" at substage 2
 * (Table 7.1, which reprints Table 5.2 and highlights its substage-2 rows).
 *
 * <p>Their temporal courses follow Figs. 6.7 and 7.2 as the text of §6.5, §6.6 and §7.4 describes
 * them, with the names, order and edges of the real minds the experiment package builds
 * ({@code ValidationAgent}, {@code LearningAgent}), so that {@link CourseComparison} passes on
 * them: the constants below are those names, and each step's note gives the thesis's name for it
 * ("Fig. 6.7: Get Sonar Codelet", "SonarMO", ...). Where the real wiring refines the text it says
 * so: the state discretiser is a codelet of its own between the maps and the Learner; decision
 * making writes WINNER (this cycle's index, which the rotate behaviours read) besides WINNERS;
 * the ground-truth reader runs first. One course per design: an attentive design's course is its
 * SALIENCE_SONAR mind, whose state discretiser reads both the salience map and the sonars (the
 * SALIENCE and SONAR minds each drop one of the two edges). Without the experiment package on the
 * class path a design deploys its {@link DeclaredDeployment declared structure}.
 */
public final class ThesisDesigns {

    /** Id of the §6.6 attentional modules validation. */
    public static final String VALIDATION = "VALIDATION";

    // Codelets: the names the real minds give them (AttentionPathway, LearningAgent,
    // ValidationAgent); each course step's note says which codelet of Figs. 6.7 / 7.2 it is.
    /** Reads the sonars (thesis "Get Sonar Codelet"). */
    public static final String GET_SONAR = "GetSonarCodelet";
    /** Reads the laser (thesis "Get Laser Codelet"). */
    public static final String GET_LASER = "GetLaserCodelet";
    /** Reads the attentive robot's pose (thesis "Ground Truth Codelet", §7.4 "GroundThruth"). */
    public static final String GROUND_TRUTH = "GroundTruthCodelet";
    /** Sensory memory of the sonar (thesis "Sonar Buffer Generator Codelet"). */
    public static final String SONAR_BUFFER = "SensorBuffer[SONAR]";
    /** Sensory memory of the laser (thesis "Laser Buffer Generator Codelet"). */
    public static final String LASER_BUFFER = "SensorBuffer[LASER]";
    /** F1, eqs. 6.1-6.4 (thesis "Direction FM Generator Codelet"). */
    public static final String DIRECTION_FM = "DirectionFeatureMap";
    /** F2, eq. 6.5 (thesis "Distance FM Generator Codelet"). */
    public static final String DISTANCE_FM = "DistanceFeatureMap";
    /** The weighted sum of the feature maps (thesis "Combined FM Codelet"). */
    public static final String COMBINED_FM = "CombinedFeatureMap";
    /** Combined map times attentional map (thesis "Salience Map Codelet"). */
    public static final String SALIENCE = "SalienceMap";
    /** Winner-takes-all, winners and the attentional map (thesis "Decision Making Codelet"). */
    public static final String DECISION = "DecisionMaking";
    /** Turns the salience map and/or the sonars into the learner's state (eq. 7.1; part of the thesis's Learner). */
    public static final String STATE_DISCRETISER = "StateDiscretiser";
    /** Q-learning over the attentional space, §7.4 (thesis "Learner Codelet"). */
    public static final String LEARNER_CODELET = "Learner";
    /** Learning: applies the WheelsContainer's choice (thesis "Motor Codelet", §7.4). */
    public static final String MOTOR_CODELET = "WheelsCommand";
    /** Validation: applies the fixed wheel speeds (thesis "Motor Codelet", Fig. 6.7). */
    public static final String VALIDATION_MOTOR = "MotorCodelet";
    /** Behaviour: move forward (thesis "Move Forward Codelet"). */
    public static final String MOVE_FORWARD = "MOVE_FORWARD";
    /** Behaviour: turn left. */
    public static final String TURN_LEFT = "TURN_LEFT";
    /** Behaviour: turn right. */
    public static final String TURN_RIGHT = "TURN_RIGHT";
    /** Behaviour: do nothing. */
    public static final String DO_NOTHING = "DO_NOTHING";
    /** Behaviour: rotate towards the winner (App. A). */
    public static final String ROTATE_TOWARDS = "ROTATE_TOWARDS_WINNER";
    /** Behaviour: rotate away from the winner (App. A). */
    public static final String ROTATE_AWAY = "ROTATE_AWAY_FROM_WINNER";

    // Memories, as the real minds name them (thesis names in brackets): each is the constant of the
    // package that writes it.
    /** Sonar readings [SonarMO]. */
    public static final String SONAR_MO = GetSonarCodelet.OUTPUT;
    /** Laser readings [LaserMO]. */
    public static final String LASER_MO = GetLaserCodelet.OUTPUT;
    /** The attentive robot's pose [GroundTMO, §7.4]. */
    public static final String GROUND_T_MO = GroundTruthCodelet.OUTPUT;
    /** Recent sonar readings [SonarBufferMO]. */
    public static final String SONAR_BUFFER_MO = AttentionPathway.SONAR_BUFFER;
    /** Recent laser readings [LaserBufferMO]. */
    public static final String LASER_BUFFER_MO = AttentionPathway.LASER_BUFFER;
    /** F1 [DirectionFMMO]. */
    public static final String DIRECTION_FM_MO = AttentionPathway.DIRECTION_FEATURE_MAP;
    /** F2 [DistanceFMMO]. */
    public static final String DISTANCE_FM_MO = AttentionPathway.DISTANCE_FEATURE_MAP;
    /** Feature-map weights [§6.1 "WeigthMO"]. */
    public static final String WEIGHTS_MO = AttentionPathway.FEATURE_WEIGHTS;
    /** The combined feature map [CombinedFMMO]. */
    public static final String COMBINED_FM_MO = AttentionPathway.COMBINED_FEATURE_MAP;
    /** The salience map [SalienceMapMO]. */
    public static final String SALIENCE_MAP_MO = AttentionPathway.SALIENCE_MAP;
    /** The attentional map [AttentionalMapMO]. */
    public static final String ATTENTIONAL_MAP_MO = AttentionPathway.ATTENTIONAL_MAP;
    /** The active winners [WinnersMO]. */
    public static final String WINNERS_MO = AttentionPathway.WINNERS;
    /** This cycle's winner index, what the rotate behaviours aim at (part of the thesis's WinnersMO). */
    public static final String WINNER_MO = AttentionPathway.WINNER;
    /** The learner's discretised state (eq. 7.1; inside the thesis's Learner). */
    public static final String STATE_MO = LearnerCodelet.STATE_MEMORY;
    /** The learner's action [§7.4 "ActionListMO"]. */
    public static final String ACTION_LIST_MO = LearnerCodelet.ACTION_MEMORY;
    /** The behaviours' wheel commands, a memory container [§7.4 WheelsContainer]. */
    public static final String WHEELS_CONTAINER = WheelsContainer.NAME;
    /** Validation: the fixed wheel speeds {left, right} [Fig. 6.7: LeftWheelSpeedMO, RightWheelSpeedMO]. */
    public static final String WHEELS_MO = "WHEELS";

    // Devices.
    /** The eight front sonars. */
    public static final String SONAR_DEVICE = "Sonar";
    /** The 2D laser scanner. */
    public static final String LASER_DEVICE = "Laser";
    /** The simulator's pose of the attentive robot. */
    public static final String GROUND_TRUTH_DEVICE = "Ground truth";
    /** The left wheel. */
    public static final String LEFT_WHEEL = "Left wheel";
    /** The right wheel. */
    public static final String RIGHT_WHEEL = "Right wheel";

    /** The catalog's touch sensor. */
    public static final String TACT = "Tact (pressure sensors)";
    /** The catalog's hearing sensor. */
    public static final String HEARING = "Hearing (microphone)";

    /** State mode: states from the salience map. */
    public static final String MODE_SALIENCE = "SALIENCE";
    /** State mode: states from the sonars. */
    public static final String MODE_SONAR = "SONAR";
    /** State mode: salience digits plus a sonar digit. */
    public static final String MODE_SALIENCE_SONAR = "SALIENCE_SONAR";
    /** The non-attentive agent (EXP01, EXP04). */
    public static final String MODE_NON_ATTENTIVE = "NON_ATTENTIVE";

    private static final CatalogLink TOUCH_2 = CatalogLink.of("5.2", 2, "An external source touches the robot");
    private static final CatalogLink BEEP_2 = CatalogLink.of("5.2", 2, "An external source emits a beep near the robot");

    private static final String PURPOSE_7_1 = "Learn to detect and react to saliences in the environment (§7.1): the"
            + " objectives of substage 2 of 'Search for touch and sound source', looking at the source of a touch"
            + " or a sound, here with the sonars and the laser in place of touch and hearing.";

    private static final String STATIC_SCENE = "Closed arena with walls and static objects (Fig. 7.6a); every episode"
            + " starts from a random collision-free pose; 1000 training episodes of at most 700 actions, then 3 greedy"
            + " test runs (§7.5)";
    private static final String DYNAMIC_SCENE = "The arena of Fig. 7.6b: walls and static objects plus a second Pioneer"
            + " (sonars only) running the Braitenberg controller, so the salience source can move; episodes as in"
            + " EXP01 (§7.5)";

    private ThesisDesigns() {
    }

    /** @return the §6.6 validation and EXP01-EXP06, in that order */
    public static List<ExperimentDesign> all() {
        return List.of(validation(), exp01(), exp02(), exp03(), exp04(), exp05(), exp06());
    }

    // ---------------------------------------------------------------- §6.6

    /** @return the attentional modules validation experiment of §6.6 (Fig. 6.7) */
    public static ExperimentDesign validation() {
        TemporalCourse.Builder c = TemporalCourse.builder();
        attentionMemories(c);
        c.given(WHEELS_MO, ACTUATORS);
        sensing(c, false);
        attentionPathway(c);
        c.step(CourseStep.of(MOTOR, VALIDATION_MOTOR, ACTUATORS).reads(WHEELS_MO).devices(LEFT_WHEEL, RIGHT_WHEEL)
                .note("Fig. 6.7: Motor Codelet, reading LeftWheelSpeedMO and RightWheelSpeedMO (here one WHEELS"
                        + " memory); applies the fixed wheel speeds, 0: the robot stands still"));
        TemporalCourse course = c.build();
        return ExperimentDesign.builder(VALIDATION)
                .title("Attentional modules validation (§6.6)")
                .sources("thesis §6.1-6.6, Figs. 6.1, 6.7, 6.9")
                .purpose("Test that the attentional modules of CONAIM deployed in CST work as proposed (§6.6): the"
                        + " sensor codelets fill the sensory memory, the feature maps and the combined map are built,"
                        + " the salience map is the combined map times the attentional map, and decision making elects"
                        + " winners and moves attention with inhibition of return. It exercises the bottom-up"
                        + " pathway that Chapter 7's substage-2 experiments rest on.", TOUCH_2, BEEP_2)
                .robotics(new RoboticsEquivalent("One immobile attentive Pioneer P3-DX with sonars and laser; static"
                        + " walls and coloured objects, and a second Pioneer (sonars only) moving around it with the"
                        + " Braitenberg controller (§6.6, Fig. 6.9)",
                        List.of(sonar(), laser(), leftWheel(), rightWheel()),
                        List.of(tactBySonar(), hearingByLaser())))
                .module(SENSORS, "GetSonarCodelet and GetLaserCodelet read the body into SONAR and LASER (SonarMO,"
                        + " LaserMO)")
                .module(SENSORY_MEMORY, "the buffer generators keep the last readings of each sensor")
                .module(FEATURE_MAPS, "direction F1 (eqs. 6.1-6.4) and distance F2 (eq. 6.5), 8 values each")
                .module(FEATURE_WEIGHTS, "FEATURE_WEIGHTS (WeightsMO), all 1.0 (§7.3: all have the same importance)")
                .module(COMBINED_FEATURE_MAP, "the weighted sum of F1 and F2")
                .module(SALIENCE_MAP, "combined map times the attentional map, point to point")
                .module(ATTENTIONAL_MAP, "initialised to ones; excitation then inhibition of return around each winner")
                .module(DECISION_MAKING, "winner-takes-all over the salience map; WINNER, this cycle's index, and"
                        + " WINNERS, the list of active winners")
                .module(ACTUATORS, "the motor codelet keeps both wheels at 0 (WHEELS)")
                .course(course)
                .deployment(new DeclaredDeployment(course, "thesis Fig. 6.7"))
                .criterion(EvaluationCriterion.threshold("maps every cycle", "validation.cyclesWithAllMaps.fraction", EQ, 1,
                        "every cycle after the first has the direction, distance, combined, salience and attentional"
                                + " maps, 8 values each (§6.6)"))
                .criterion(EvaluationCriterion.threshold("salience is the product", "validation.salienceProductError.max",
                        LE, 1e-12, "the salience map equals the combined map times the previous attentional map, point to"
                                + " point (§6.6: 'correctly multiplying the Combined Feature Map with the Attentional Map')"))
                .criterion(EvaluationCriterion.threshold("attentional map starts at one",
                        "validation.initialAttentionalMap.deviationFromOne.max", EQ, 0,
                        "the attentional map is initialised with unit values, an environment without winners (§6.6)"))
                .criterion(EvaluationCriterion.threshold("attention moves", "validation.winners.distinctIndices", GE, 2,
                        "winners are elected at two or more salience-map indices during the run (§6.6)"))
                .criterion(EvaluationCriterion.threshold("inhibition of return", "validation.ior.inhibitedCycles", GT, 0,
                        "in some cycle the attentional map is below 1 at a winner's index during its inhibition period"
                                + " (§3.2.1: IOR makes it difficult to keep attention on the same location)"))
                .build();
    }

    // ---------------------------------------------------------------- §7.5

    /** @return EXP01: the non-attentive agent in the static scene (§7.5.1) */
    public static ExperimentDesign exp01() {
        return nonAttentive("EXP01", "static", STATIC_SCENE, "§7.5.1");
    }

    /** @return EXP02: the attentive agent that goes to the salience, static scene */
    public static ExperimentDesign exp02() {
        return attentive("EXP02", true, "static", STATIC_SCENE, 1692.66, 692.66, 365, 261.66, "EXP01");
    }

    /** @return EXP03: the attentive agent that keeps away from the salience, static scene */
    public static ExperimentDesign exp03() {
        return attentive("EXP03", false, "static", STATIC_SCENE, 271.66, 238, 226, 261.66, "EXP01");
    }

    /** @return EXP04: the non-attentive agent in the dynamic scene */
    public static ExperimentDesign exp04() {
        return nonAttentive("EXP04", "dynamic", DYNAMIC_SCENE, "§7.5, second experimental set");
    }

    /** @return EXP05: as EXP02 in the dynamic scene */
    public static ExperimentDesign exp05() {
        return attentive("EXP05", true, "dynamic", DYNAMIC_SCENE, 590, 320, 242.3, 125.6, "EXP04");
    }

    /** @return EXP06: as EXP03 in the dynamic scene */
    public static ExperimentDesign exp06() {
        return attentive("EXP06", false, "dynamic", DYNAMIC_SCENE, 257, 222.6, 122.3, 125.6, "EXP04");
    }

    private static ExperimentDesign nonAttentive(String id, String scene, String environment, String section) {
        TemporalCourse.Builder c = TemporalCourse.builder()
                .memory(GROUND_T_MO, SENSORS).memory(SONAR_MO, SENSORS).memory(STATE_MO, LEARNER)
                .memory(ACTION_LIST_MO, WORKING_MEMORY).container(WHEELS_CONTAINER, MOTOR_MEMORY);
        c.step(groundTruthStep().note("Fig. 7.2: Ground Truth Codelet -> GroundTMO; the attentive robot's pose"
                + " (x, y, yaw); the run reads it for its metrics, no codelet of this mind does"));
        c.step(CourseStep.of(SENSING, GET_SONAR, SENSORS).devices(SONAR_DEVICE).writes(SONAR_MO)
                .note("Fig. 7.2: Get Sonar Codelet -> SonarMO; the 8 front sonar readings"));
        c.step(CourseStep.of(LEARNING, STATE_DISCRETISER, LEARNER).reads(SONAR_MO).writes(STATE_MO)
                .note("part of the thesis's Learner Codelet: the state from the 8 sonar readings (SONAR mode, eq. 7.1)"));
        c.step(CourseStep.of(LEARNING, LEARNER_CODELET, LEARNER).reads(STATE_MO).writes(ACTION_LIST_MO)
                .note("Fig. 7.2: Learner Codelet -> ActionListMO; Q-learning, actions of eq. 7.2, rewards of eq. 7.3"));
        List<String> behaviours = List.of(MOVE_FORWARD, TURN_LEFT, TURN_RIGHT, DO_NOTHING);
        for (String b : behaviours) {
            c.step(CourseStep.of(BEHAVIOR, b, BEHAVIOURS).reads(ACTION_LIST_MO).writes(WHEELS_CONTAINER)
                    .note("fixed wheel speeds; evaluation 1 in the container when the action is its own, else 0"));
        }
        c.step(motorStep());
        TemporalCourse course = c.build();
        ExperimentDesign.Builder b = ExperimentDesign.builder(id)
                .title("Non-attentive agent, " + scene + " scene (" + section + ")")
                .sources("thesis §7.1-7.5, " + section + ", eqs. 7.2-7.3, Fig. 7.6")
                .purpose(PURPOSE_7_1 + " This is the control: the robot learns to explore the environment to the"
                        + " fullest without crashing, without any influence of an attentional system; its states come"
                        + " from the sonar readings.", TOUCH_2, BEEP_2)
                .robotics(new RoboticsEquivalent(environment,
                        List.of(sonar(), groundTruth(), leftWheel(), rightWheel()),
                        List.of(tactBySonar(), SensorSubstitution.omitted(HEARING, "the non-attentive control uses the"
                                + " sonar readings only (§7.5.1); the laser, which stands in for hearing in the attentive"
                                + " experiments, is not part of its state"))))
                .module(SENSORS, "GroundTruthCodelet and GetSonarCodelet")
                .module(WORKING_MEMORY, "ACTION (ActionListMO), the action chosen in this cycle")
                .module(PROCEDURAL_MEMORY, "the Q table inside the Learner codelet: how to act in each state")
                .module(LEARNER, "StateDiscretiser (sonars to STATE, eq. 7.1) and Learner: Q-learning over the sonar"
                        + " space (ε 0.95 decaying to 0, α 0.5, γ 0.9)")
                .module(BEHAVIOURS, "move forward, turn left, turn right, do nothing (eq. 7.2)")
                .module(MOTOR_MEMORY, "WheelsContainer: the behaviour with evaluation 1 wins (subsumption)")
                .module(ACTUATORS, "WheelsCommand (the thesis's Motor Codelet) sets both wheel speeds")
                .course(course)
                .deployment(new DeclaredDeployment(course, "thesis Fig. 7.2 without the attentional pathway"));
        learningCriterion(b, MODE_NON_ATTENTIVE);
        b.criterion(EvaluationCriterion.threshold("mostly forward", "test.fraction.MOVE_FORWARD." + MODE_NON_ATTENTIVE,
                GT, 0.5, "in testing, more than half of the actions move forward: the thesis's non-attentive"
                        + " trajectories are 'almost a linear path, with little curves' (§7.5)"));
        return b.build();
    }

    private static ExperimentDesign attentive(String id, boolean towards, String scene, String environment,
            double salience, double sonar, double salienceSonar, double nonAttentive, String control) {
        String rotate = towards ? ROTATE_TOWARDS : ROTATE_AWAY;
        String action = towards ? "ROTATE_TOWARDS_WINNER" : "ROTATE_AWAY_FROM_WINNER";
        TemporalCourse.Builder c = TemporalCourse.builder();
        attentionMemories(c);
        c.memory(GROUND_T_MO, SENSORS).memory(STATE_MO, LEARNER).memory(ACTION_LIST_MO, WORKING_MEMORY)
                .container(WHEELS_CONTAINER, MOTOR_MEMORY);
        sensing(c, true);
        attentionPathway(c);
        c.step(CourseStep.of(LEARNING, STATE_DISCRETISER, LEARNER).reads(SALIENCE_MAP_MO, SONAR_MO).writes(STATE_MO)
                .note("part of the thesis's Learner Codelet: the state (eq. 7.1) from the salience map and the sonars"
                        + " (SALIENCE_SONAR mode; the SALIENCE mode reads only the salience map, SONAR only the sonars)"));
        c.step(CourseStep.of(LEARNING, LEARNER_CODELET, LEARNER).reads(STATE_MO).writes(ACTION_LIST_MO)
                .note("Fig. 7.2: Learner Codelet -> ActionListMO; Q-learning over the state"));
        c.step(CourseStep.of(BEHAVIOR, MOVE_FORWARD, BEHAVIOURS).reads(ACTION_LIST_MO).writes(WHEELS_CONTAINER)
                .note("both wheels forward"));
        c.step(CourseStep.of(BEHAVIOR, rotate, BEHAVIOURS).reads(ACTION_LIST_MO, WINNER_MO, GROUND_T_MO)
                .writes(WHEELS_CONTAINER).note("P controller (Kp 8) to yaw + sonarAngle(winner)" + (towards ? "" : " + π")
                        + " (Fig. 7.4, App. A); the winner is this cycle's index, WINNER"));
        c.step(CourseStep.of(BEHAVIOR, DO_NOTHING, BEHAVIOURS).reads(ACTION_LIST_MO).writes(WHEELS_CONTAINER)
                .note("both wheels at 0"));
        c.step(motorStep());
        TemporalCourse course = c.build();
        String goal = towards ? "to approach (turn towards) the salience it detects" : "to keep away (turn away) from"
                + " the salience it detects";
        ExperimentDesign.Builder b = ExperimentDesign.builder(id)
                .title("Attentive agent, " + (towards ? "go to salience" : "keep away from salience") + ", " + scene
                        + " scene (§7.5)")
                .sources("thesis §7.1-7.5, Figs. 7.1-7.6; action set inferred from §7.5's results (SPEC §7)")
                .purpose(PURPOSE_7_1 + " The attentive robot learns " + goal + " while exploring without crashing,"
                        + " over three state spaces: the salience map, the sonars, and both (§7.5).", TOUCH_2, BEEP_2)
                .robotics(new RoboticsEquivalent(environment,
                        List.of(sonar(), laser(), groundTruth(), leftWheel(), rightWheel()),
                        List.of(tactBySonar(), hearingByLaser())));
        attentionModules(b);
        b.module(ConaimModule.WORKING_MEMORY, "ACTION (ActionListMO), the action chosen in this cycle")
                .module(PROCEDURAL_MEMORY, "the Q table inside the Learner codelet: how to act in each state")
                .module(LEARNER, "StateDiscretiser (salience map and/or sonars to STATE, eq. 7.1) and Learner:"
                        + " Q-learning over the attentional space (ε 0.95 decaying to 0, α 0.5, γ 0.9)")
                .module(BEHAVIOURS, "move forward, " + (towards ? "rotate towards" : "rotate away from")
                        + " the winner, do nothing")
                .module(MOTOR_MEMORY, "WheelsContainer: the behaviour with evaluation 1 wins (subsumption)")
                .module(ACTUATORS, "WheelsCommand (the thesis's Motor Codelet) sets both wheel speeds")
                .course(course)
                .deployment(new DeclaredDeployment(course, "thesis Fig. 7.2"));
        for (String mode : List.of(MODE_SALIENCE, MODE_SONAR, MODE_SALIENCE_SONAR)) {
            learningCriterion(b, mode);
        }
        String metric = "test.actions." + action + ".";
        String source = "thesis §7.5: " + id + " " + action + " " + num(salience) + " (salience), " + num(sonar)
                + " (sonar), " + num(salienceSonar) + " (salience + sonar)";
        b.criterion(EvaluationCriterion.relative("salience beats sonar", metric + MODE_SALIENCE, GT, metric + MODE_SONAR,
                "in testing the salience mode rotates " + (towards ? "towards" : "away from")
                        + " the winner more often than the sonar mode (" + source + ")"));
        b.criterion(EvaluationCriterion.relative("salience beats salience+sonar", metric + MODE_SALIENCE, GT,
                metric + MODE_SALIENCE_SONAR, "as above against the salience + sonar mode (" + source + ")"));
        b.criterion(EvaluationCriterion.relative("salience beats the non-attentive turns", metric + MODE_SALIENCE, GT,
                "test.actions.TURNS." + MODE_NON_ATTENTIVE, "the salience mode's count exceeds the turns of the"
                        + " non-attentive agent of the same scene, " + control + " (thesis: " + num(salience) + " against "
                        + num(nonAttentive) + ")"));
        b.criterion(EvaluationCriterion.threshold("95% smaller input", "state.inputReduction." + MODE_SALIENCE, GE, 0.95,
                "the salience state has 8 dimensions against the 8 + 180 of the sensors it is built from:"
                        + " 1 - 8/188 = 0.957 (§7.5)"));
        return b.build();
    }

    private static String num(double v) {
        return EvaluationCriterion.format(v);
    }

    private static void learningCriterion(ExperimentDesign.Builder b, String mode) {
        b.criterion(EvaluationCriterion.relative("learns (" + mode + ")", "train.reward.lastWindow." + mode, GT,
                "train.reward.firstWindow." + mode, "the mean episode reward of the last training window exceeds that"
                        + " of the first (the rising reward curves of Figs. 7.7 ff.)"));
    }

    // ---------------------------------------------------------------- shared parts

    private static void attentionMemories(TemporalCourse.Builder c) {
        c.memory(SONAR_MO, SENSORS).memory(LASER_MO, SENSORS)
                .memory(SONAR_BUFFER_MO, SENSORY_MEMORY).memory(LASER_BUFFER_MO, SENSORY_MEMORY)
                .memory(DIRECTION_FM_MO, FEATURE_MAPS).memory(DISTANCE_FM_MO, FEATURE_MAPS)
                .given(WEIGHTS_MO, FEATURE_WEIGHTS)
                .memory(COMBINED_FM_MO, COMBINED_FEATURE_MAP).memory(SALIENCE_MAP_MO, SALIENCE_MAP)
                .memory(ATTENTIONAL_MAP_MO, ATTENTIONAL_MAP).memory(WINNERS_MO, DECISION_MAKING)
                .memory(WINNER_MO, DECISION_MAKING);
    }

    /** The sensor readers, in the real minds' order: the ground truth (learning only) first. */
    private static void sensing(TemporalCourse.Builder c, boolean groundTruth) {
        if (groundTruth) {
            c.step(groundTruthStep());
        }
        c.step(CourseStep.of(SENSING, GET_SONAR, SENSORS).devices(SONAR_DEVICE).writes(SONAR_MO)
                .note("Fig. 6.7: Get Sonar Codelet -> SonarMO; the 8 front sonar readings"));
        c.step(CourseStep.of(SENSING, GET_LASER, SENSORS).devices(LASER_DEVICE).writes(LASER_MO)
                .note("Fig. 6.7: Get Laser Codelet -> LaserMO; the 180 laser readings"));
    }

    private static CourseStep groundTruthStep() {
        return CourseStep.of(SENSING, GROUND_TRUTH, SENSORS).devices(GROUND_TRUTH_DEVICE).writes(GROUND_T_MO)
                .note("Fig. 7.2: Ground Truth Codelet -> GroundTMO; the attentive robot's pose (x, y, yaw)");
    }

    private static void attentionPathway(TemporalCourse.Builder c) {
        c.step(CourseStep.of(PERCEPTION, SONAR_BUFFER, SENSORY_MEMORY).reads(SONAR_MO).writes(SONAR_BUFFER_MO)
                .note("Fig. 6.7: Sonar Buffer Generator Codelet -> SonarBufferMO; keeps the last sonar snapshots"));
        c.step(CourseStep.of(PERCEPTION, LASER_BUFFER, SENSORY_MEMORY).reads(LASER_MO).writes(LASER_BUFFER_MO)
                .note("Fig. 6.7: Laser Buffer Generator Codelet -> LaserBufferMO; keeps the last laser snapshots"));
        c.step(CourseStep.of(PERCEPTION, DIRECTION_FM, FEATURE_MAPS).reads(SONAR_BUFFER_MO, LASER_BUFFER_MO)
                .writes(DIRECTION_FM_MO).note("Fig. 6.7: Direction FM Generator Codelet -> DirectionFMMO; F1,"
                        + " approaching / receding / unchanged (eqs. 6.1-6.4)"));
        c.step(CourseStep.of(PERCEPTION, DISTANCE_FM, FEATURE_MAPS).reads(LASER_BUFFER_MO).writes(DISTANCE_FM_MO)
                .note("Fig. 6.7: Distance FM Generator Codelet -> DistanceFMMO; F2, deviation from the mean laser"
                        + " distance (eq. 6.5)"));
        c.step(CourseStep.of(ATTENTION, COMBINED_FM, COMBINED_FEATURE_MAP).reads(DIRECTION_FM_MO, DISTANCE_FM_MO, WEIGHTS_MO)
                .writes(COMBINED_FM_MO).note("Fig. 6.7: Combined FM Codelet (WeigthMO) -> CombinedFMMO; C = sum of w_k F_k"));
        c.step(CourseStep.of(ATTENTION, SALIENCE, SALIENCE_MAP).reads(COMBINED_FM_MO, ATTENTIONAL_MAP_MO)
                .writes(SALIENCE_MAP_MO).note("Fig. 6.7: Salience Map Codelet -> SalienceMapMO; L = C times the"
                        + " previous cycle's attentional map"));
        c.step(CourseStep.of(ATTENTION, DECISION, DECISION_MAKING).reads(SALIENCE_MAP_MO)
                .writes(ATTENTIONAL_MAP_MO, WINNERS_MO, WINNER_MO).note("Fig. 6.7: Decision Making Codelet -> WinnersMO,"
                        + " AttentionalMapMO; winner-takes-all (WINNER: this cycle's index), the active winners, and"
                        + " excitation and IOR for the next cycle"));
    }

    private static void attentionModules(ExperimentDesign.Builder b) {
        b.module(SENSORS, "GroundTruthCodelet, GetSonarCodelet and GetLaserCodelet")
                .module(SENSORY_MEMORY, "the buffer generators keep the last readings of each sensor")
                .module(FEATURE_MAPS, "direction F1 (eqs. 6.1-6.4) and distance F2 (eq. 6.5)")
                .module(FEATURE_WEIGHTS, "FEATURE_WEIGHTS (WeightsMO), all 1.0 (§7.3: all have the same importance)")
                .module(COMBINED_FEATURE_MAP, "the weighted sum of F1 and F2")
                .module(SALIENCE_MAP, "combined map times attentional map; the learner's state (modes SALIENCE, SALIENCE_SONAR)")
                .module(ATTENTIONAL_MAP, "excitation then inhibition of return around each winner")
                .module(DECISION_MAKING, "winner-takes-all; WINNER, this cycle's index, gives the rotation target;"
                        + " WINNERS, the active winners");
    }

    private static CourseStep motorStep() {
        return CourseStep.of(MOTOR, MOTOR_CODELET, ACTUATORS).reads(WHEELS_CONTAINER).devices(LEFT_WHEEL, RIGHT_WHEEL)
                .note("Fig. 7.2: Motor Codelet; applies the container's chosen wheel speeds");
    }

    private static Device sonar() {
        return Device.sensor(SONAR_DEVICE, "8 front sonars of the Pioneer P3-DX, +90° to -90°, range 0-1 m (§6.2.1)");
    }

    private static Device laser() {
        return Device.sensor(LASER_DEVICE, "2D laser scanner, 180 readings over the front 180°, range 0-10 m (§6.2.2)");
    }

    private static Device groundTruth() {
        return Device.sensor(GROUND_TRUTH_DEVICE, "the simulator's pose (x, y, yaw) of the attentive robot (§7.2)");
    }

    private static Device leftWheel() {
        return Device.actuator(LEFT_WHEEL, "left wheel angular speed, rad/s");
    }

    private static Device rightWheel() {
        return Device.actuator(RIGHT_WHEEL, "right wheel angular speed, rad/s");
    }

    private static SensorSubstitution tactBySonar() {
        return SensorSubstitution.by(TACT, SONAR_DEVICE, "the Pioneer has no tact sensors (§7.2); the short-range"
                + " front sonars (1 m) detect what comes close to the body");
    }

    private static SensorSubstitution hearingByLaser() {
        return SensorSubstitution.by(HEARING, LASER_DEVICE, "the Pioneer has no microphone (§7.2); the long-range"
                + " laser (10 m), at another height than the sonars, gives the second modality (§6.3: inter-modal"
                + " perception from two sources)");
    }

    /** @return the ids of {@link #all()}, in order */
    public static List<String> ids() {
        List<String> out = new ArrayList<>();
        all().forEach(d -> out.add(d.id()));
        return out;
    }
}
