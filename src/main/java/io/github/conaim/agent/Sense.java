package io.github.conaim.agent;

import io.github.conaim.attention.pioneer.TouchHearingAttention;
import io.github.conaim.core.CyclePhase;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.core.Mind;
import io.github.conaim.robot.BumperReading;
import io.github.conaim.robot.Bumpers;
import io.github.conaim.robot.LaserScanner;
import io.github.conaim.robot.Microphones;
import io.github.conaim.robot.SonarArray;
import io.github.conaim.robot.codelets.GetLaserCodelet;
import io.github.conaim.robot.codelets.GetSensorCodelet;
import io.github.conaim.robot.codelets.GetSonarCodelet;
import io.github.conaim.sensory.pioneer.HearingFeatureMapCodelet;
import io.github.conaim.sensory.pioneer.TouchFeatureMapCodelet;
import io.github.conaim.sensory.pioneer.TouchHearingFeatureParameters;
import java.util.List;
import java.util.Objects;

/**
 * One sense of an agent: the capability it needs from the body, what it installs in the mind,
 * and the memories it offers to state encoders and behaviours ({@link Senses#of}).
 * An {@link AgentSpec} lists its senses; {@link LearningAgent.Builder#build()} refuses, by the
 * sense's name, one whose capability the body lacks, then installs each in the listed order.
 *
 * <p>What a sense installs:
 * <ul>
 *   <li>SENSING: a codelet that copies the capability's reading into the memory
 *       {@link Installed#reading()}, whose value is a {@link #readingType()};</li>
 *   <li>PERCEPTION, optionally: a feature map ({@link Installed#featureMap()}, a
 *       {@link io.github.conaim.sensory.TimedMap} over the eight sonar sectors). For an attentive
 *       agent every sense's feature map joins the combined map after F1 and F2, in the listed
 *       order, with its {@link Installed#weight()}.</li>
 * </ul>
 * The sonar and laser readings are the inputs of the attention pathway, which buffers them and
 * computes F1 and F2 from both (thesis Fig. 6.7); they have no feature map of their own.
 *
 * <p>The four built-in senses are {@link Sonar}, {@link Laser}, {@link Touch} and {@link Hearing}.
 * A sense of one's own implements this interface; its codelets are its own.
 */
public interface Sense {

    /** @return the sense's name, unique in an agent (the built-ins: sonar, laser, touch, hearing) */
    String name();

    /** @return the body capability the sense reads, e.g. {@link SonarArray} */
    Class<?> capability();

    /** @return the type of the value its reading memory holds, e.g. {@code double[]} */
    Class<?> readingType();

    /**
     * Installs the sense's codelets and memories.
     *
     * @param mind the mind
     * @param body the body, an instance of {@link #capability()}
     * @return the memories installed
     */
    Installed install(Mind mind, Object body);

    /**
     * The space of this sense's reading in an {@link Environment}'s observation, under the sense's
     * name: a {@link Space.Box} or {@link Space.Discrete} named {@link #name()}. By default none: the
     * sense is not observed. The built-in touch and hearing declare theirs; sonar and laser are the
     * observation's own fields.
     *
     * @param body the body, an instance of {@link #capability()}
     * @return the space, or null when the sense is not observed
     */
    default Space observationSpace(Object body) {
        return null;
    }

    /**
     * The reading as the observation holds it, for a sense that declares an
     * {@link #observationSpace}: a {@code double[]} for a box (by default the reading itself, when
     * it is one), an {@link Integer} for a discrete space.
     *
     * @param reading the value of the sense's reading memory, null before the first sensing
     * @return the observed value, or null when there is none yet
     * @throws IllegalStateException by default, for a reading that is not a {@code double[]}
     */
    default Object observe(Object reading) {
        if (reading == null || reading instanceof double[]) {
            return reading;
        }
        throw new IllegalStateException("the sense " + name() + " reads a " + reading.getClass().getName()
                + ": it must say how its reading is observed (Sense.observe)");
    }

    /**
     * What a sense installed.
     *
     * @param sense      the sense
     * @param reading    the memory its SENSING codelet fills
     * @param featureMap its feature map's memory, or null when it has none
     * @param weight     the feature map's initial weight in the combined map (unused without one)
     */
    record Installed(Sense sense, MemoryObject reading, MemoryObject featureMap, double weight) {

        /** @throws NullPointerException on a null sense or reading */
        public Installed {
            Objects.requireNonNull(sense, "sense");
            Objects.requireNonNull(reading, "reading");
        }
    }

    /**
     * @param attentive whether the agent attends
     * @return the thesis's senses: sonar and laser for an attentive agent, sonar alone otherwise
     */
    static List<Sense> defaults(boolean attentive) {
        return attentive ? List.of(new Sonar(), new Laser()) : List.of(new Sonar());
    }

    /**
     * The range sensors ({@link SonarArray}), read into memory {@value GetSonarCodelet#OUTPUT}
     * ({@code double[]}, metres): the learner's state and F1 read them.
     */
    record Sonar() implements Sense {
        @Override
        public String name() {
            return "sonar";
        }

        @Override
        public Class<?> capability() {
            return SonarArray.class;
        }

        @Override
        public Class<?> readingType() {
            return double[].class;
        }

        @Override
        public Installed install(Mind mind, Object body) {
            MemoryObject m = mind.createMemoryObject(GetSonarCodelet.OUTPUT);
            GetSonarCodelet c = new GetSonarCodelet((SonarArray) body, GetSonarCodelet.OUTPUT);
            c.addOutput(m);
            mind.insertCodelet(c, CyclePhase.SENSING);
            return new Installed(this, m, null, 0);
        }
    }

    /**
     * The laser ({@link LaserScanner}), read into memory {@value GetLaserCodelet#OUTPUT}
     * ({@code double[]}, metres): F1 and F2 read it.
     */
    record Laser() implements Sense {
        @Override
        public String name() {
            return "laser";
        }

        @Override
        public Class<?> capability() {
            return LaserScanner.class;
        }

        @Override
        public Class<?> readingType() {
            return double[].class;
        }

        @Override
        public Installed install(Mind mind, Object body) {
            MemoryObject m = mind.createMemoryObject(GetLaserCodelet.OUTPUT);
            GetLaserCodelet c = new GetLaserCodelet((LaserScanner) body, GetLaserCodelet.OUTPUT);
            c.addOutput(m);
            mind.insertCodelet(c, CyclePhase.SENSING);
            return new Installed(this, m, null, 0);
        }
    }

    /**
     * The bumper ring ({@link Bumpers}), read into memory {@value TouchHearingAttention#BUMPER}
     * (a {@link BumperReading}), and the touch feature map
     * {@value TouchHearingAttention#TOUCH_FEATURE_MAP} (beyond the thesis).
     *
     * @param weight   the map's initial weight in the combined map
     * @param features the map's parameters
     */
    record Touch(double weight, TouchHearingFeatureParameters features) implements Sense {

        /** @throws IllegalArgumentException on a non-finite weight */
        public Touch {
            Objects.requireNonNull(features, "features");
            if (!Double.isFinite(weight)) {
                throw new IllegalArgumentException("the touch weight must be finite, got " + weight);
            }
        }

        /** Weight 1, the default parameters. */
        public Touch() {
            this(1.0, TouchHearingFeatureParameters.DEFAULTS);
        }

        @Override
        public String name() {
            return "touch";
        }

        @Override
        public Class<?> capability() {
            return Bumpers.class;
        }

        @Override
        public Class<?> readingType() {
            return BumperReading.class;
        }

        @Override
        public Installed install(Mind mind, Object body) {
            Bumpers b = (Bumpers) body;
            MemoryObject bumper = mind.createMemoryObject(TouchHearingAttention.BUMPER);
            mind.insertCodelet(new GetSensorCodelet<>(b.getBumper(), bumper), CyclePhase.SENSING);
            MemoryObject map = mind.createMemoryObject(TouchHearingAttention.TOUCH_FEATURE_MAP);
            double[] bearings = new double[b.getBumperSegments()];
            for (int k = 0; k < bearings.length; k++) {
                bearings[k] = b.getBumperSegmentBearing(k);
            }
            mind.insertCodelet(new TouchFeatureMapCodelet(bumper, map, bearings, features), CyclePhase.PERCEPTION);
            return new Installed(this, bumper, map, weight);
        }

        /** @return a box of the ring's segments, 1 where a segment was in contact during the last cycle, else 0 */
        @Override
        public Space observationSpace(Object body) {
            return new Space.Box(name(), List.of(((Bumpers) body).getBumperSegments()), 0.0, 1.0,
                    "per bumper segment, 1 when it was in contact during the last cycle, else 0");
        }

        @Override
        public Object observe(Object reading) {
            if (!(reading instanceof BumperReading r)) {
                return null;
            }
            double[] out = new double[r.segments()];
            for (int k = 0; k < out.length; k++) {
                out[k] = r.inContact(k) ? 1.0 : 0.0;
            }
            return out;
        }
    }

    /**
     * The microphone pair ({@link Microphones}), read into memory
     * {@value TouchHearingAttention#MICROPHONES} ({@code double[]} {left, right}), and the hearing
     * feature map {@value TouchHearingAttention#HEARING_FEATURE_MAP} (beyond the thesis).
     *
     * @param weight   the map's initial weight in the combined map
     * @param features the map's parameters
     */
    record Hearing(double weight, TouchHearingFeatureParameters features) implements Sense {

        /** @throws IllegalArgumentException on a non-finite weight */
        public Hearing {
            Objects.requireNonNull(features, "features");
            if (!Double.isFinite(weight)) {
                throw new IllegalArgumentException("the hearing weight must be finite, got " + weight);
            }
        }

        /** Weight 1, the default parameters. */
        public Hearing() {
            this(1.0, TouchHearingFeatureParameters.DEFAULTS);
        }

        @Override
        public String name() {
            return "hearing";
        }

        @Override
        public Class<?> capability() {
            return Microphones.class;
        }

        @Override
        public Class<?> readingType() {
            return double[].class;
        }

        @Override
        public Installed install(Mind mind, Object body) {
            MemoryObject mics = mind.createMemoryObject(TouchHearingAttention.MICROPHONES);
            mind.insertCodelet(new GetSensorCodelet<>(((Microphones) body).getMicrophones(), mics),
                    CyclePhase.SENSING);
            MemoryObject map = mind.createMemoryObject(TouchHearingAttention.HEARING_FEATURE_MAP);
            mind.insertCodelet(new HearingFeatureMapCodelet(mics, map, features), CyclePhase.PERCEPTION);
            return new Installed(this, mics, map, weight);
        }

        /** @return a box of the two microphones' intensities {left, right}, 0 in silence, unbounded above */
        @Override
        public Space observationSpace(Object body) {
            return new Space.Box(name(), List.of(2), 0.0, Double.POSITIVE_INFINITY,
                    "the microphones' intensities {left, right}, 0 in silence (1 = a level-1 source at 1 m)");
        }
    }
}
