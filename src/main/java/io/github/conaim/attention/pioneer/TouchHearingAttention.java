package io.github.conaim.attention.pioneer;

import io.github.conaim.attention.ExponentialInhibitionOfReturn;
import io.github.conaim.core.CyclePhase;
import io.github.conaim.core.Memory;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.core.Mind;
import io.github.conaim.robot.Bumpers;
import io.github.conaim.robot.LaserScanner;
import io.github.conaim.robot.Microphones;
import io.github.conaim.robot.OutsideCommunication;
import io.github.conaim.robot.SonarArray;
import io.github.conaim.robot.codelets.GetLaserCodelet;
import io.github.conaim.robot.codelets.GetSensorCodelet;
import io.github.conaim.robot.codelets.GetSonarCodelet;
import io.github.conaim.sensory.TimedMap;
import io.github.conaim.sensory.pioneer.HearingFeatureMapCodelet;
import io.github.conaim.sensory.pioneer.TouchFeatureMapCodelet;
import io.github.conaim.sensory.pioneer.TouchHearingFeatureParameters;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

/**
 * The Pioneer's attentional pathway with touch and hearing: {@link AttentionPathway}
 * plus, when enabled, the bumper and microphone readers (SENSING, memories {@value #BUMPER} and
 * {@value #MICROPHONES}), the touch and hearing feature maps (PERCEPTION, {@value #TOUCH_FEATURE_MAP},
 * {@value #HEARING_FEATURE_MAP}) and their weights in the combined map:
 *
 * <pre>  C[n] = w1·F1[n] + w2·F2[n] + w_touch·T[n] + w_hearing·H[n]</pre>
 *
 * The weights memory {@code FEATURE_WEIGHTS} holds them in that order (the disabled maps left
 * out). {@link Options#OFF} installs exactly {@code AttentionPathway.install(mind, body, params)},
 * which is what EXP01-EXP06 use.
 */
public final class TouchHearingAttention {

    /** Memory name: the bumper reading. */
    public static final String BUMPER = "BUMPER";
    /** Memory name: the microphone intensities {left, right}. */
    public static final String MICROPHONES = "MICROPHONES";
    /** Memory name: the touch feature map. */
    public static final String TOUCH_FEATURE_MAP = "TOUCH_FM";
    /** Memory name: the hearing feature map. */
    public static final String HEARING_FEATURE_MAP = "HEARING_FM";

    /**
     * Which senses join the combined map, and how much they weigh.
     *
     * @param touch         install the touch map
     * @param hearing       install the hearing map
     * @param touchWeight   its initial weight in the combined map
     * @param hearingWeight its initial weight
     * @param features      the maps' parameters
     */
    public record Options(boolean touch, boolean hearing, double touchWeight, double hearingWeight,
            TouchHearingFeatureParameters features) {

        /** Neither map: the thesis pathway. */
        public static final Options OFF = new Options(false, false, 1.0, 1.0, TouchHearingFeatureParameters.DEFAULTS);
        /** Both maps, weight 1 each (as F1 and F2, §7.3). */
        public static final Options BOTH = new Options(true, true, 1.0, 1.0, TouchHearingFeatureParameters.DEFAULTS);

        /** @throws IllegalArgumentException on a non-finite weight */
        public Options {
            Objects.requireNonNull(features, "features");
            if (!Double.isFinite(touchWeight) || !Double.isFinite(hearingWeight)) {
                throw new IllegalArgumentException("weights must be finite, got " + touchWeight + ", " + hearingWeight);
            }
        }

        /** @return these options with other weights */
        public Options withWeights(double touchW, double hearingW) {
            return new Options(touch, hearing, touchW, hearingW, features);
        }
    }

    private final AttentionPathway pathway;
    private final MemoryObject touch;
    private final MemoryObject hearing;

    private TouchHearingAttention(AttentionPathway pathway, MemoryObject touch, MemoryObject hearing) {
        this.pathway = pathway;
        this.touch = touch;
        this.hearing = hearing;
    }

    /**
     * Installs the pathway with the chosen senses.
     *
     * @param mind    the mind
     * @param body    the body; must implement {@link Bumpers} for the touch map and
     *                {@link Microphones} for the hearing map
     * @param params  the pathway's parameters (F1, F2, IOR)
     * @param options which maps, and their weights
     * @return the pathway and the new memories
     * @throws IllegalArgumentException if a map is enabled and the body has no touch or hearing
     */
    public static TouchHearingAttention install(Mind mind, OutsideCommunication body, AttentionParameters params,
            Options options) {
        Objects.requireNonNull(body, "body");
        return install(mind, body, body, body instanceof Bumpers b ? b : null,
                body instanceof Microphones m ? m : null, params, options);
    }

    /**
     * Installs the pathway on a body given by its capabilities, with its range sensors, its laser
     * and, as the options ask, its bumper and microphones.
     *
     * @param mind    the mind
     * @param ranges  the body's range sensors
     * @param scanner the body's laser
     * @param touch   the body's bumpers; may be null when the options do not enable touch
     * @param hearing the body's microphones; may be null when the options do not enable hearing
     * @param params  the pathway's parameters (F1, F2, IOR)
     * @param options which maps, and their weights
     * @return the pathway and the new memories
     * @throws IllegalArgumentException if a map is enabled and the body has not its capability
     */
    public static TouchHearingAttention install(Mind mind, SonarArray ranges, LaserScanner scanner, Bumpers touch,
            Microphones hearing, AttentionParameters params, Options options) {
        Objects.requireNonNull(options, "options");
        if (options.touch() && touch == null) {
            throw new IllegalArgumentException("the body " + ranges.getClass().getName() + " has no touch"
                    + " (it does not implement Bumpers)");
        }
        if (options.hearing() && hearing == null) {
            throw new IllegalArgumentException("the body " + ranges.getClass().getName() + " has no hearing"
                    + " (it does not implement Microphones)");
        }
        AttentionPathway.Readings readings = AttentionPathway.installSensing(mind, ranges, scanner);
        if (!options.touch() && !options.hearing()) {
            return new TouchHearingAttention(AttentionPathway.install(mind, readings.sonar(), readings.laser(), params),
                    null, null);
        }
        MemoryObject sonar = readings.sonar();
        MemoryObject laser = readings.laser();
        List<Memory> maps = new ArrayList<>();
        List<Double> weights = new ArrayList<>();
        MemoryObject touchMap = null;
        MemoryObject hearingMap = null;
        TouchHearingFeatureParameters f = options.features();
        if (options.touch()) {
            MemoryObject bumper = mind.createMemoryObject(BUMPER);
            mind.insertCodelet(new GetSensorCodelet<>(touch.getBumper(), bumper), CyclePhase.SENSING);
            touchMap = mind.createMemoryObject(TOUCH_FEATURE_MAP);
            double[] bearings = new double[touch.getBumperSegments()];
            for (int k = 0; k < bearings.length; k++) {
                bearings[k] = touch.getBumperSegmentBearing(k);
            }
            mind.insertCodelet(new TouchFeatureMapCodelet(bumper, touchMap, bearings, f), CyclePhase.PERCEPTION);
            maps.add(touchMap);
            weights.add(options.touchWeight());
        }
        if (options.hearing()) {
            MemoryObject mics = mind.createMemoryObject(MICROPHONES);
            mind.insertCodelet(new GetSensorCodelet<>(hearing.getMicrophones(), mics), CyclePhase.SENSING);
            hearingMap = mind.createMemoryObject(HEARING_FEATURE_MAP);
            mind.insertCodelet(new HearingFeatureMapCodelet(mics, hearingMap, f), CyclePhase.PERCEPTION);
            maps.add(hearingMap);
            weights.add(options.hearingWeight());
        }
        double[] w = weights.stream().mapToDouble(Double::doubleValue).toArray();
        AttentionPathway p = AttentionPathway.install(mind, sonar, laser, params,
                new ExponentialInhibitionOfReturn(params.ior()), maps, w);
        return new TouchHearingAttention(p, touchMap, hearingMap);
    }

    /**
     * Wraps a pathway whose touch and hearing maps were installed elsewhere (by an agent's
     * senses).
     *
     * @param pathway the attentional pathway
     * @param touch   the touch map's memory, or null
     * @param hearing the hearing map's memory, or null
     * @return the handles
     */
    public static TouchHearingAttention of(AttentionPathway pathway, MemoryObject touch, MemoryObject hearing) {
        return new TouchHearingAttention(Objects.requireNonNull(pathway, "pathway"), touch, hearing);
    }

    /** @return the attentional pathway (maps, winners) */
    public AttentionPathway pathway() {
        return pathway;
    }

    /** @return the touch map's memory, or null when not installed */
    public MemoryObject getTouchMemory() {
        return touch;
    }

    /** @return the hearing map's memory, or null when not installed */
    public MemoryObject getHearingMemory() {
        return hearing;
    }

    /** @return the last touch map, or null */
    public TimedMap touch() {
        return touch == null ? null : (TimedMap) touch.getI();
    }

    /** @return the last hearing map, or null */
    public TimedMap hearing() {
        return hearing == null ? null : (TimedMap) hearing.getI();
    }
}
