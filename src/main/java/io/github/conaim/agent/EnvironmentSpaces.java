package io.github.conaim.agent;

import io.github.conaim.attention.ExponentialInhibitionOfReturn;
import io.github.conaim.attention.InhibitionOfReturn;
import io.github.conaim.attention.pioneer.AttentionPathway;
import io.github.conaim.learning.Action;
import io.github.conaim.learning.ActionSet;
import io.github.conaim.robot.LaserScanner;
import io.github.conaim.robot.SonarArray;
import io.github.conaim.sensory.TimedMap;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/** The spaces of an {@link Environment}, built from its spec and body (see {@link Environment#observationSpace()}). */
final class EnvironmentSpaces {

    private EnvironmentSpaces() {
    }

    static ActionSpace actionSpace(ActionSet set) {
        List<String> names = new ArrayList<>();
        StringBuilder meaning = new StringBuilder("the index of the action to carry out:");
        for (int i = 0; i < set.size(); i++) {
            Action a = set.get(i);
            names.add(a.name());
            meaning.append(i == 0 ? " " : ", ").append(i).append(' ').append(a.name())
                    .append(" (").append(a.motion()).append(')');
        }
        return new ActionSpace(new Space.Discrete("action", 0, set.size(), meaning.toString()), names);
    }

    /**
     * What each field of an {@link Environment.Observation} is, its shape and range, for this spec and body:
     * <ul>
     *   <li>{@code sonar}: a box of the body's range sensor count (the Pioneer: 8), in metres,
     *       {@code [0, R]} with R the body's {@link SonarArray#getSonarRange()} (the Pioneer: 1 m;
     *       the simulated world clamps its noisy readings to that range; a body of one's own is
     *       trusted to);</li>
     *   <li>{@code laser}: attentive, a box of the attention parameters' laser ray count (180), in
     *       metres, {@code [0, R]} with R the body's {@link LaserScanner#getLaserRange()} (10 m);
     *       non-attentive, {@link Space.Absent} (the observation holds null);</li>
     *   <li>{@code salience}: attentive, a box of the range sensor count, {@code L = C ⊙ M}. Its
     *       bounds are derived for the thesis's pathway (the feature maps F1, F2 ∈ [0, 1] only, no
     *       top-down map, SPEC §5's {@link ExponentialInhibitionOfReturn}): C lies in
     *       {@code [Σ min(0, w), Σ max(0, w)]} over the spec's feature weights, and M in
     *       {@code [1 + Σ min(0, δ(kP)), 1 + Σ max(0, δ(kP))]}, δ the course's amplitude at k
     *       cycles of P ms after a firing (at most one winner fires per cycle); the box is the
     *       products' hull (SPEC defaults, weights 1 and 1: about [−15.5, 17.3]; the values seen lie far inside it).
     *       Any other pathway (a sense's own feature map, a top-down map, another inhibition of
     *       return) is unbounded, {@code (−∞, ∞)}. Weights rewritten in the memory
     *       {@value AttentionPathway#FEATURE_WEIGHTS} while the mind runs are not covered.
     *       Non-attentive: absent;</li>
     *   <li>{@code winner}: attentive, {@code −1 … n − 1} (n the range sensor count; −1 when no
     *       value of L is positive); non-attentive, the one value −1;</li>
     *   <li>{@code state}: {@code 0 … stateCount() − 1}.</li>
     * </ul>
     */
    static ObservationSpace observationSpace(MindWiring.Assembly b, MindWiring.Wiring w) {
        AgentSpec spec = b.spec();
        int n = w.senses().sonarBearings().length;
        double sonarRange = ((SonarArray) b.body()).getSonarRange();
        Space.Box sonar = new Space.Box("sonar", List.of(n), 0.0, sonarRange,
                "the range readings in metres, index 0 the first bearing (the Pioneer: +90°, leftmost), up to the"
                        + " range " + sonarRange + " m");
        Space.Discrete state = new Space.Discrete("state", 0, w.encoder().stateCount(),
                "the discretised state of the spec's encoder, the row a tabular learner uses");
        AttentionPathway a = w.senses().attention();
        if (a == null) {
            String why = "a non-attentive agent has no ";
            return fields(sonar, new Space.Absent("laser", why + "laser sense: null"), b, w,
                    new Space.Absent("salience", why + "salience map: null"),
                    new Space.Discrete("winner", -1, 1, why + "attention: always -1"), state);
        }
        int rays = spec.attention().features().laserCount();
        double laserRange = ((LaserScanner) b.body()).getLaserRange();
        Space.Box laser = new Space.Box("laser", List.of(rays), 0.0, laserRange,
                "the laser readings in metres, index 0 leftmost, up to the range " + laserRange + " m");
        double[] bounds = salienceBounds(b, w);
        Space.Box salience = new Space.Box("salience", List.of(n), bounds[0], bounds[1],
                "the salience map L = C ⊙ M, one value per range sensor"
                        + (Double.isFinite(bounds[0]) ? ": the thesis's pathway, bounded by the feature weights and the"
                                + " inhibition of return" : ": unbounded, the pathway has maps or an inhibition of"
                                        + " return beyond the thesis's"));
        Space.Discrete winner = new Space.Discrete("winner", -1, n + 1,
                "the index of the range sensor whose direction attention chose (argmax of L), -1 when no value"
                        + " of L is positive");
        return fields(sonar, laser, b, w, salience, winner, state);
    }

    /** The fields in order: sonar, laser, every further sense that declares a space, salience, winner, state. */
    private static ObservationSpace fields(Space.Box sonar, Space laser, MindWiring.Assembly b, MindWiring.Wiring w,
            Space salience, Space.Discrete winner, Space.Discrete state) {
        List<Space> fields = new ArrayList<>(List.of(sonar, laser));
        fields.addAll(senseSpaces(b, w).values());
        fields.addAll(List.of(salience, winner, state));
        return new ObservationSpace(fields);
    }

    /** The spaces the senses beyond sonar and laser declare, by sense name, in the spec's order. */
    static Map<String, Space> senseSpaces(MindWiring.Assembly b, MindWiring.Wiring w) {
        Map<String, Space> out = new LinkedHashMap<>();
        for (Sense.Installed i : w.senses().installed().values()) {
            String name = i.sense().name();
            if (Environment.THESIS_FIELDS.contains(name)) {
                continue;
            }
            Space space = i.sense().observationSpace(b.body());
            if (space == null) {
                continue;
            }
            if (!space.name().equals(name) || space instanceof Space.Absent) {
                throw new IllegalArgumentException("the sense " + name + " declares the observation space " + space
                        + ": it must be a box or discrete space named " + name);
            }
            out.put(name, space);
        }
        return out;
    }

    /** {low, high} of L for the thesis's pathway, or (−∞, ∞) when it is not derivable. */
    static double[] salienceBounds(MindWiring.Assembly b, MindWiring.Wiring w) {
        double[] none = {Double.NEGATIVE_INFINITY, Double.POSITIVE_INFINITY};
        AgentSpec spec = b.spec();
        InhibitionOfReturn ior = b.ior();
        boolean extraMaps = w.senses().installed().values().stream().anyMatch(i -> i.featureMap() != null);
        if (spec.attention().topDown().enabled() || extraMaps
                || !spec.attention().features().directionScore().unitInterval()
                || !(ior == null || ior instanceof ExponentialInhibitionOfReturn)) {
            return none;
        }
        ExponentialInhibitionOfReturn course = ior == null
                ? new ExponentialInhibitionOfReturn(spec.attention().ior()) : (ExponentialInhibitionOfReturn) ior;
        double cLow = 0;
        double cHigh = 0;
        for (double weight : spec.attention().featureWeights()) {
            cLow += Math.min(0, weight);
            cHigh += Math.max(0, weight);
        }
        long period = MindWiring.cyclePeriodMs(b.body()); // the mind steps the body's period
        double mLow = 1;
        double mHigh = 1;
        for (long elapsed = 0; elapsed <= course.getParameters().courseMs(); elapsed += period) {
            double d = course.amplitude(elapsed);
            mLow += Math.min(0, d);
            mHigh += Math.max(0, d);
        }
        double[] p = {cLow * mLow, cLow * mHigh, cHigh * mLow, cHigh * mHigh};
        double low = Math.min(Math.min(p[0], p[1]), Math.min(p[2], p[3]));
        double high = Math.max(Math.max(p[0], p[1]), Math.max(p[2], p[3]));
        return new double[] {low, high};
    }

    /** The senses beyond sonar and laser that declare an observation space, in the spec's order. */
    static List<Sense.Installed> observedSenses(MindWiring.Assembly b, MindWiring.Wiring w) {
        List<Sense.Installed> observed = new ArrayList<>();
        for (String name : senseSpaces(b, w).keySet()) {
            observed.add(w.senses().of(name));
        }
        return List.copyOf(observed);
    }

    /** The observation the mind's memories hold now. */
    static Environment.Observation observe(MindWiring.Wiring w, List<Sense.Installed> observedSenses) {
        AttentionPathway a = w.senses().attention();
        double[] sonar = (double[]) w.senses().sonar().getI();
        double[] laser = a == null ? null : (double[]) a.getLaserMemory().getI();
        TimedMap salience = a == null ? null : a.salience();
        if (observedSenses.isEmpty()) {
            return new Environment.Observation(sonar, laser, salience == null ? null : salience.toArray(),
                    a == null ? -1 : a.winner(), (Integer) w.state().getI());
        }
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("sonar", sonar);
        m.put("laser", laser);
        for (Sense.Installed i : observedSenses) {
            m.put(i.sense().name(), i.sense().observe(i.reading().getI()));
        }
        m.put("salience", salience == null ? null : salience.toArray());
        m.put("winner", a == null ? -1 : a.winner());
        m.put("state", (Integer) w.state().getI());
        return Environment.Observation.of(m);
    }

    /**
     * Writes the observation the mind's memories hold now into {@code out}, flattened as
     * {@link ObservationSpace#flatten} would flatten {@link #observe}'s: sonar, laser, the observed
     * senses, salience, winner, state (absent fields left out, a missing value as NaN).
     */
    static void flatten(MindWiring.Wiring w, List<Sense.Installed> observedSenses, ObservationSpace space, double[] out) {
        AttentionPathway a = w.senses().attention();
        int k = copy((double[]) w.senses().sonar().getI(), space.sonar().size(), out, 0);
        if (a != null) {
            k = copy((double[]) a.getLaserMemory().getI(), ((Space.Box) space.laser()).size(), out, k);
        }
        for (Sense.Installed i : observedSenses) {
            Object v = i.sense().observe(i.reading().getI());
            k = copy(v instanceof double[] d ? d : null, space.field(i.sense().name()).flatSize(), out, k);
            if (v instanceof Integer n) {
                out[k - 1] = n;
            }
        }
        if (a != null) {
            TimedMap salience = a.salience();
            int n = ((Space.Box) space.salience()).size();
            for (int j = 0; j < n; j++) {
                out[k + j] = salience == null ? Double.NaN : salience.get(j);
            }
            k += n;
        }
        out[k++] = a == null ? -1 : a.winner();
        out[k] = (Integer) w.state().getI();
    }

    private static int copy(double[] v, int n, double[] out, int k) {
        if (v == null) {
            java.util.Arrays.fill(out, k, k + n, Double.NaN);
        } else {
            if (v.length != n) {
                throw new IllegalArgumentException("a reading has " + v.length + " values, its space " + n);
            }
            System.arraycopy(v, 0, out, k, n);
        }
        return k + n;
    }

    /** Writes {@code image} to {@code file} as PNG, atomically (a temporary file, then a rename). */
    static java.nio.file.Path writePng(java.awt.image.BufferedImage image, java.nio.file.Path file) {
        io.github.conaim.core.io.AtomicFiles.write(file, out -> {
            if (!javax.imageio.ImageIO.write(image, "png", out)) {
                throw new java.io.IOException("no PNG writer available");
            }
        });
        return file;
    }
}
