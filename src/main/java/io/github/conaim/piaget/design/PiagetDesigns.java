package io.github.conaim.piaget.design;

import static io.github.conaim.core.CyclePhase.ATTENTION;
import static io.github.conaim.core.CyclePhase.BEHAVIOR;
import static io.github.conaim.core.CyclePhase.LEARNING;
import static io.github.conaim.core.CyclePhase.MOTOR;
import static io.github.conaim.core.CyclePhase.PERCEPTION;
import static io.github.conaim.core.CyclePhase.SENSING;
import static io.github.conaim.piaget.design.Comparison.GE;
import static io.github.conaim.piaget.design.Comparison.GT;
import static io.github.conaim.piaget.design.Comparison.LT;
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

import io.github.conaim.attention.pioneer.TouchHearingAttention;
import java.util.ArrayList;
import java.util.List;

/**
 * The Piagetian experiments beyond the thesis, declared with the six-step methodology:
 * {@value #TOUCH} and {@value #SOUND} (Table 5.2 substages 1-2) and {@value #TRACK} (Table 5.1
 * substages 1-3). They run with {@code scripts/conaim piaget run}; the metric keys of their criteria
 * are the ones {@code io.github.conaim.app.report.PiagetReport} measures. Deployment: the
 * declared structure (the runnable wiring is {@code PiagetAgent}).
 */
public final class PiagetDesigns {

    /** What the declared deployments name: the mind the runs use is not registered as a deployment. */
    private static final String RUN_BY = "the Piagetian course, which the runs wire as io.github.conaim.experiment.piaget.PiagetAgent";

    /** Id of the touch experiment. */
    public static final String TOUCH = "TOUCH";
    /** Id of the hearing experiment. */
    public static final String SOUND = "SOUND";
    /** Id of the tracking experiment. */
    public static final String TRACK = "TRACK";

    /** The bumper ring device. */
    public static final String BUMPER_DEVICE = "Bumper ring";
    /** The microphone pair device. */
    public static final String MICROPHONE_DEVICE = "Microphone pair";
    /** The catalog's vision sensor. */
    public static final String VISION = "Vision";

    // the names the running agent gives them (TouchHearingAttention), as the thesis designs use theirs
    private static final String BUMPER_MO = TouchHearingAttention.BUMPER;
    private static final String MICROPHONES_MO = TouchHearingAttention.MICROPHONES;
    private static final String TOUCH_FM_MO = TouchHearingAttention.TOUCH_FEATURE_MAP;
    private static final String HEARING_FM_MO = TouchHearingAttention.HEARING_FEATURE_MAP;
    private static final String GET_BUMPER = "GetBumperCodelet";
    private static final String GET_MICROPHONES = "GetMicrophonesCodelet";
    private static final String TOUCH_FM = "TouchFeatureMap";
    private static final String HEARING_FM = "HearingFeatureMap";

    private PiagetDesigns() {
    }

    /** @return TOUCH, SOUND and TRACK, in that order */
    public static List<ExperimentDesign> all() {
        return List.of(touch(), sound(), track());
    }

    /** @return the ids of {@link #all()} */
    public static List<String> ids() {
        List<String> out = new ArrayList<>();
        all().forEach(d -> out.add(d.id()));
        return out;
    }

    /** @return Table 5.2 substages 1-2, touch */
    public static ExperimentDesign touch() {
        return stimulus(TOUCH, true);
    }

    /** @return Table 5.2 substages 1-2, hearing */
    public static ExperimentDesign sound() {
        return stimulus(SOUND, false);
    }

    private static ExperimentDesign stimulus(String id, boolean touch) {
        String activity = touch ? "An external source touches the robot" : "An external source emits a beep near the robot";
        String key = touch ? "touch" : "sound";
        TemporalCourse.Builder c = TemporalCourse.builder();
        visualMemories(c);
        String mo = touch ? BUMPER_MO : MICROPHONES_MO;
        String fm = touch ? TOUCH_FM_MO : HEARING_FM_MO;
        c.memory(mo, SENSORS).memory(fm, FEATURE_MAPS);
        commonMemories(c);
        visualSensing(c);
        c.step(CourseStep.of(SENSING, touch ? GET_BUMPER : GET_MICROPHONES, SENSORS)
                .devices(touch ? BUMPER_DEVICE : MICROPHONE_DEVICE).writes(mo)
                .note(touch ? "per segment: in contact this cycle, time of the last contact"
                        : "left and right intensities"));
        groundTruth(c);
        visualPathway(c);
        c.step(CourseStep.of(PERCEPTION, touch ? TOUCH_FM : HEARING_FM, FEATURE_MAPS).reads(mo).writes(fm)
                .note(touch ? "recency-weighted touched direction, 8 values" : "loudness at the bearing estimated from"
                        + " the left/right difference, 8 values"));
        attention(c, List.of(fm));
        learningAndBehaviour(c);
        TemporalCourse course = c.build();
        ExperimentDesign.Builder b = ExperimentDesign.builder(id)
                .title((touch ? "Look at the source of a touch" : "Look at the source of a sound")
                        + " (Table 5.2, substages 1-2)")
                .sources("thesis Table 5.2 and §5 intro; docs/piaget-designs.md")
                .purpose("Substage 1 (reflexes): " + (touch ? "touched" : "called") + " from different places, the"
                        + " robot moves at random and does not find the source. Substage 2 (primary circular reactions):"
                        + " it learns to turn and look at the source, without intention. The salience map now includes"
                        + " the " + (touch ? "touch" : "hearing") + " feature map.",
                        CatalogLink.of("5.2", 1, activity), CatalogLink.of("5.2", 2, activity))
                .robotics(new RoboticsEquivalent("An open floor with nothing to see, the robot on the spot with a"
                        + " random heading; " + (touch ? "a finger touches one of 8 body segments (front, sides, rear,"
                        + " both sides) every 3 s" : "four hidden beepers 1-2 m away beep in turn, one every 3 s")
                        + " (scenes/" + key + ".json)",
                        List.of(touch ? Device.sensor(BUMPER_DEVICE, "8 contact segments around the body by bearing"
                                + " (docs/scenes.md)") : Device.sensor(MICROPHONE_DEVICE, "left and right microphones"
                                + " at (0, ±0.20) m, inverse-square intensity, body shadow (docs/scenes.md)"),
                                sonar(), laser(), groundTruth(), wheel("Left wheel"), wheel("Right wheel")),
                        List.of(touch ? SensorSubstitution.by(ThesisDesigns.TACT, BUMPER_DEVICE,
                                "the simulated bumper ring is the pressure sensor (the real Pioneer had none, §7.2)")
                                : SensorSubstitution.by(ThesisDesigns.HEARING, MICROPHONE_DEVICE,
                                "the simulated microphone pair (the real Pioneer had none, §7.2)"))));
        modules(b, touch ? "direction F1, distance F2 and the touch map" : "direction F1, distance F2 and the hearing map");
        b.course(course).deployment(new DeclaredDeployment(course, RUN_BY));
        String m = key + ".headingError.";
        b.criterion(EvaluationCriterion.relative("substage 2 looks at the source", m + "learned", LT, m + "random",
                "mean |heading error| to the source in the 2 s after each stimulus: the learned agent's is below the"
                        + " random agent's"));
        b.criterion(EvaluationCriterion.threshold("substage 1 does not identify the source", m + "random", GE, 60,
                "the random agent's mean error stays near that of a random heading (90° for uniform bearings): at"
                        + " least 60° (Table 5.2 substage 1: random moves / does not identify the source)"));
        return b.build();
    }

    /** @return Table 5.1 substages 1-3, track objects */
    public static ExperimentDesign track() {
        TemporalCourse.Builder c = TemporalCourse.builder();
        visualMemories(c);
        commonMemories(c);
        visualSensing(c);
        groundTruth(c);
        visualPathway(c);
        attention(c, List.of());
        learningAndBehaviour(c);
        TemporalCourse course = c.build();
        String a25 = "Position robot in front of an object at 25 cm";
        ExperimentDesign.Builder b = ExperimentDesign.builder(TRACK)
                .title("Track a moving object (Table 5.1, substages 1-3)")
                .sources("thesis Table 5.1 and §5 intro; docs/piaget-designs.md")
                .purpose("Keep a moving object of primary colour in view: at substage 1 (25 cm) a slowly moving object"
                        + " is tracked and a quickly moving one is not; at substage 2 (80 cm) and 3 (1.5 m) an object at"
                        + " medium speed is tracked. Speeds are angular speeds seen from the robot (slow 0.2, medium"
                        + " 0.6, fast 3.0 rad/s); the failure comes from the robot's turning limit (2 rad/s) and the"
                        + " one-cycle latency of the pathway.",
                        new CatalogLink("5.1", 1, a25, "Track object with the look"),
                        new CatalogLink("5.1", 1, a25, "Do not follow the object with the look"),
                        CatalogLink.of("5.1", 2, "Position robot in front of an object at 80 cm"),
                        new CatalogLink("5.1", 3, "Position robot in front of an object at 1.5m",
                                "Track object with the look"))
                .robotics(new RoboticsEquivalent("An open floor; a ball (r = 0.05 m) orbits the robot, starting straight"
                        + " ahead, at 25 cm, 80 cm or 1.5 m from its front face (scenes/track-*.json)",
                        List.of(sonar(), laser(), groundTruth(), wheel("Left wheel"), wheel("Right wheel")),
                        List.of(SensorSubstitution.by(VISION, ThesisDesigns.LASER_DEVICE, "the 2D world has no camera:"
                                + " the laser's 180 rays (and the sonars within 1 m) see the ball; acuity and the"
                                + " field of view of the table are not modelled"))));
        modules(b, "direction F1 (RARITY) and distance F2");
        b.course(course).deployment(new DeclaredDeployment(course, RUN_BY));
        String m = "track.inView.learned.";
        b.criterion(EvaluationCriterion.threshold("substage 1 tracks the slow object", m + "s1-slow", GE, 0.5,
                "the ball is within ±15° of the heading more than half the time (Table 5.1 substage 1: 'Track object"
                        + " with the look')"));
        b.criterion(EvaluationCriterion.threshold("substage 1 does not follow the fast object", m + "s1-fast", LT, 0.2,
                "in view less than 20% of the time (Table 5.1 substage 1: 'Do not follow the object with the look')"));
        b.criterion(EvaluationCriterion.relative("slow beats fast", m + "s1-slow", GT, m + "s1-fast",
                "the slowly moving object is kept in view longer than the fast one"));
        b.criterion(EvaluationCriterion.threshold("substage 2 tracks at medium speed", m + "s2-medium", GE, 0.5,
                "80 cm, medium speed: in view more than half the time (Table 5.1 substage 2)"));
        b.criterion(EvaluationCriterion.threshold("substage 3 tracks at medium speed", m + "s3-medium", GE, 0.5,
                "1.5 m, medium speed: in view more than half the time (Table 5.1 substage 3)"));
        return b.build();
    }

    // ---------------------------------------------------------------- shared parts

    private static void visualMemories(TemporalCourse.Builder c) {
        c.memory(ThesisDesigns.SONAR_MO, SENSORS).memory(ThesisDesigns.LASER_MO, SENSORS)
                .memory(ThesisDesigns.SONAR_BUFFER_MO, SENSORY_MEMORY).memory(ThesisDesigns.LASER_BUFFER_MO, SENSORY_MEMORY)
                .memory(ThesisDesigns.DIRECTION_FM_MO, FEATURE_MAPS).memory(ThesisDesigns.DISTANCE_FM_MO, FEATURE_MAPS);
    }

    private static void commonMemories(TemporalCourse.Builder c) {
        c.given(ThesisDesigns.WEIGHTS_MO, FEATURE_WEIGHTS)
                .memory(ThesisDesigns.COMBINED_FM_MO, COMBINED_FEATURE_MAP)
                .memory(ThesisDesigns.SALIENCE_MAP_MO, SALIENCE_MAP)
                .memory(ThesisDesigns.ATTENTIONAL_MAP_MO, ATTENTIONAL_MAP)
                .memory(ThesisDesigns.WINNERS_MO, DECISION_MAKING)
                .memory(ThesisDesigns.GROUND_T_MO, SENSORS)
                .memory(ThesisDesigns.ACTION_LIST_MO, WORKING_MEMORY)
                .container(ThesisDesigns.WHEELS_CONTAINER, MOTOR_MEMORY);
    }

    private static void visualSensing(TemporalCourse.Builder c) {
        c.step(CourseStep.of(SENSING, ThesisDesigns.GET_SONAR, SENSORS).devices(ThesisDesigns.SONAR_DEVICE)
                .writes(ThesisDesigns.SONAR_MO).note("the 8 front sonar readings"));
        c.step(CourseStep.of(SENSING, ThesisDesigns.GET_LASER, SENSORS).devices(ThesisDesigns.LASER_DEVICE)
                .writes(ThesisDesigns.LASER_MO).note("the 180 laser readings"));
    }

    private static void groundTruth(TemporalCourse.Builder c) {
        c.step(CourseStep.of(SENSING, ThesisDesigns.GROUND_TRUTH, SENSORS).devices(ThesisDesigns.GROUND_TRUTH_DEVICE)
                .writes(ThesisDesigns.GROUND_T_MO).note("the robot's pose, for the rotation's target"));
    }

    private static void visualPathway(TemporalCourse.Builder c) {
        c.step(CourseStep.of(PERCEPTION, ThesisDesigns.SONAR_BUFFER, SENSORY_MEMORY).reads(ThesisDesigns.SONAR_MO)
                .writes(ThesisDesigns.SONAR_BUFFER_MO).note("keeps the last sonar snapshots"));
        c.step(CourseStep.of(PERCEPTION, ThesisDesigns.LASER_BUFFER, SENSORY_MEMORY).reads(ThesisDesigns.LASER_MO)
                .writes(ThesisDesigns.LASER_BUFFER_MO).note("keeps the last laser snapshots"));
        c.step(CourseStep.of(PERCEPTION, ThesisDesigns.DIRECTION_FM, FEATURE_MAPS)
                .reads(ThesisDesigns.SONAR_BUFFER_MO, ThesisDesigns.LASER_BUFFER_MO).writes(ThesisDesigns.DIRECTION_FM_MO)
                .note("F1, scored by RARITY: only what changes is salient"));
        c.step(CourseStep.of(PERCEPTION, ThesisDesigns.DISTANCE_FM, FEATURE_MAPS).reads(ThesisDesigns.LASER_BUFFER_MO)
                .writes(ThesisDesigns.DISTANCE_FM_MO).note("F2 (eq. 6.5)"));
    }

    private static void attention(TemporalCourse.Builder c, List<String> extra) {
        List<String> in = new ArrayList<>(List.of(ThesisDesigns.DIRECTION_FM_MO, ThesisDesigns.DISTANCE_FM_MO));
        in.addAll(extra);
        in.add(ThesisDesigns.WEIGHTS_MO);
        c.step(CourseStep.of(ATTENTION, ThesisDesigns.COMBINED_FM, COMBINED_FEATURE_MAP).reads(in.toArray(String[]::new))
                .writes(ThesisDesigns.COMBINED_FM_MO).note(extra.isEmpty() ? "C = F1 + F2" : "C = F1 + F2 + 2·(the new"
                        + " sense's map)"));
        c.step(CourseStep.of(ATTENTION, ThesisDesigns.SALIENCE, SALIENCE_MAP)
                .reads(ThesisDesigns.COMBINED_FM_MO, ThesisDesigns.ATTENTIONAL_MAP_MO).writes(ThesisDesigns.SALIENCE_MAP_MO)
                .note("L = C times the previous attentional map"));
        c.step(CourseStep.of(ATTENTION, ThesisDesigns.DECISION, DECISION_MAKING).reads(ThesisDesigns.SALIENCE_MAP_MO)
                .writes(ThesisDesigns.WINNERS_MO, ThesisDesigns.ATTENTIONAL_MAP_MO)
                .note("winner-takes-all; excitation and IOR"));
    }

    private static void learningAndBehaviour(TemporalCourse.Builder c) {
        c.step(CourseStep.of(LEARNING, ThesisDesigns.LEARNER_CODELET, LEARNER).reads(ThesisDesigns.SALIENCE_MAP_MO)
                .writes(ThesisDesigns.ACTION_LIST_MO).note("Q-learning over the salience map (eq. 7.1); reward 1 when"
                        + " looking at the stimulus (±15°), else 0; substage 1 = ε 1, frozen"));
        for (String b : List.of(ThesisDesigns.ROTATE_TOWARDS, ThesisDesigns.TURN_LEFT, ThesisDesigns.TURN_RIGHT,
                ThesisDesigns.DO_NOTHING)) {
            CourseStep s = CourseStep.of(BEHAVIOR, b, BEHAVIOURS).writes(ThesisDesigns.WHEELS_CONTAINER);
            s = b.equals(ThesisDesigns.ROTATE_TOWARDS)
                    ? s.reads(ThesisDesigns.ACTION_LIST_MO, ThesisDesigns.WINNERS_MO, ThesisDesigns.GROUND_T_MO)
                            .note("P controller to yaw + sonarAngle(winner)")
                    : s.reads(ThesisDesigns.ACTION_LIST_MO).note("fixed wheel speeds");
            c.step(s);
        }
        c.step(CourseStep.of(MOTOR, ThesisDesigns.MOTOR_CODELET, ACTUATORS).reads(ThesisDesigns.WHEELS_CONTAINER)
                .devices("Left wheel", "Right wheel").note("applies the container's chosen wheel speeds"));
    }

    private static void modules(ExperimentDesign.Builder b, String maps) {
        b.module(SENSORS, "sensor codelets and ground truth")
                .module(SENSORY_MEMORY, "sonar and laser buffers")
                .module(FEATURE_MAPS, maps)
                .module(FEATURE_WEIGHTS, "FEATURE_WEIGHTS (WeightsMO)")
                .module(COMBINED_FEATURE_MAP, "the weighted sum of the maps")
                .module(SALIENCE_MAP, "the learner's state (SALIENCE mode)")
                .module(ATTENTIONAL_MAP, "excitation then inhibition of return around each winner")
                .module(DECISION_MAKING, "winner-takes-all; the winner gives the rotation target")
                .module(WORKING_MEMORY, "ACTION (ActionListMO)")
                .module(PROCEDURAL_MEMORY, "the Q table")
                .module(LEARNER, "Q-learning over the attentional space")
                .module(BEHAVIOURS, "rotate towards the winner, turn left, turn right, do nothing")
                .module(MOTOR_MEMORY, "WheelsContainer")
                .module(ACTUATORS, "the Motor Codelet");
    }

    private static Device sonar() {
        return Device.sensor(ThesisDesigns.SONAR_DEVICE, "8 front sonars, range 1 m");
    }

    private static Device laser() {
        return Device.sensor(ThesisDesigns.LASER_DEVICE, "180-ray laser, range 10 m");
    }

    private static Device groundTruth() {
        return Device.sensor(ThesisDesigns.GROUND_TRUTH_DEVICE, "the simulator's pose of the robot");
    }

    private static Device wheel(String name) {
        return Device.actuator(name, "wheel angular speed, rad/s");
    }
}
