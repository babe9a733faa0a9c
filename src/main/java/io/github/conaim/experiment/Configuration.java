package io.github.conaim.experiment;

import io.github.conaim.learning.NamedEncoder;
import io.github.conaim.learning.StateMode;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * An experiment and a state mode: one of the 14 configurations of SPEC §7, an experiment with an
 * encoder beyond the thesis ({@link StateMode#beyondThesis()}) that it can run (any for an attentive
 * experiment, the sonar-only ones for EXP01 and EXP04), or an experiment of one's own in one of its
 * modes or those encoders.
 *
 * @param experiment the experiment
 * @param mode       one of its state modes (a built-in {@link StateMode} or an encoder of one's own,
 *                   {@link NamedEncoder}), or a built-in encoder beyond the thesis it can run
 */
public record Configuration(Experiment experiment, NamedEncoder mode) {

    /** @throws IllegalArgumentException if the experiment is not run with that mode */
    public Configuration {
        if (!experiment.modes().contains(mode) && !beyondThesisFor(experiment, mode)) {
            List<String> own = new ArrayList<>();
            for (NamedEncoder m : experiment.modes()) {
                own.add(m.slug());
            }
            List<String> beyond = new ArrayList<>();
            for (StateMode m : StateMode.values()) {
                if (beyondThesisFor(experiment, m) && !own.contains(m.slug())) {
                    beyond.add(m.slug());
                }
            }
            throw new IllegalArgumentException(experiment.name() + " is not run with mode " + mode.slug()
                    + "; its modes: " + String.join(", ", own) + (beyond.isEmpty() ? ""
                    : "; the encoders beyond the thesis it can run: " + String.join(", ", beyond)));
        }
    }

    /**
     * @return whether {@code mode} is an encoder beyond the thesis that {@code experiment} can run
     *         besides its own modes: every such encoder for an attentive experiment, those that need
     *         no attention for the others
     */
    public static boolean beyondThesisFor(Experiment experiment, NamedEncoder mode) {
        return mode instanceof StateMode && mode.beyondThesis() && (experiment.attentive() || !mode.needsAttention());
    }

    /** @return whether the configuration is one of the thesis's 14: a thesis experiment in one of its modes */
    public boolean thesis() {
        return experiment.isThesis() && !mode.beyondThesis();
    }

    /** @return every configuration, EXP01 to EXP06, modes in SPEC order */
    public static List<Configuration> all() {
        List<Configuration> out = new ArrayList<>();
        for (Experiment e : Experiment.thesis()) {
            for (NamedEncoder m : e.modes()) {
                out.add(new Configuration(e, m));
            }
        }
        return out;
    }

    /**
     * @return every configuration an experiment can run: per experiment, its thesis modes in SPEC
     *         order and then the encoders beyond the thesis it can run ({@link #beyondThesisFor});
     *         the thesis's 14 keep the order of {@link #all()}
     */
    public static List<Configuration> allWithBeyondThesis() {
        List<Configuration> out = new ArrayList<>();
        for (Experiment e : Experiment.thesis()) {
            for (NamedEncoder m : e.modes()) {
                out.add(new Configuration(e, m));
            }
            for (StateMode m : StateMode.values()) {
                if (beyondThesisFor(e, m)) {
                    out.add(new Configuration(e, m));
                }
            }
        }
        return out;
    }

    /**
     * @return the order of results and reports: the thesis's experiments' configurations as
     *         {@link #allWithBeyondThesis()} lists them, then those of one's own experiments by slug
     */
    public static java.util.Comparator<Configuration> order() {
        List<Configuration> known = allWithBeyondThesis();
        return java.util.Comparator.comparingInt((Configuration c) -> {
            int i = known.indexOf(c);
            return i < 0 ? Integer.MAX_VALUE : i;
        }).thenComparing(Configuration::slug);
    }

    /** @return e.g. {@code EXP02-salience} */
    public String slug() {
        return experiment.name() + "-" + mode.slug();
    }

    /**
     * Parses a mode as given on the command line: {@code salience}, {@code SALIENCE_SONAR},
     * {@code salience-sonar}.
     *
     * @throws IllegalArgumentException naming the known modes
     */
    public static StateMode parseMode(String text) {
        String t = text.trim().toUpperCase(Locale.ROOT).replace('-', '_').replace('+', '_');
        for (StateMode m : StateMode.values()) {
            if (m.name().equals(t)) {
                return m;
            }
        }
        throw new IllegalArgumentException("unknown mode '" + text + "'; known: salience, sonar, salience-sonar"
                + " (the thesis's), focus, focus-winner-clearance, focus-salience, sonar-sectors, sonar-nearest,"
                + " salient-clearance (beyond the thesis)");
    }

    /**
     * Parses a mode of {@code experiment}: one of its own encoders by name (as {@link #parseMode}
     * reads a name), else a built-in mode.
     *
     * @throws IllegalArgumentException naming the known modes
     */
    public static NamedEncoder parseMode(Experiment experiment, String text) {
        String t = text.trim().toUpperCase(Locale.ROOT).replace('-', '_').replace('+', '_');
        for (NamedEncoder m : experiment.modes()) {
            if (m.name().equals(t)) {
                return m;
            }
        }
        try {
            return parseMode(text);
        } catch (IllegalArgumentException e) {
            List<String> own = experiment.modes().stream().filter(m -> !(m instanceof StateMode))
                    .map(NamedEncoder::slug).toList();
            throw own.isEmpty() ? e : new IllegalArgumentException(e.getMessage() + "; " + experiment + "'s own: "
                    + String.join(", ", own));
        }
    }

    /** Equal when the experiments and the modes' names are: the slug names one configuration. */
    @Override
    public boolean equals(Object o) {
        return o instanceof Configuration c && c.experiment.equals(experiment) && c.mode.name().equals(mode.name());
    }

    @Override
    public int hashCode() {
        return 31 * experiment.hashCode() + mode.name().hashCode();
    }

    @Override
    public String toString() {
        return slug();
    }
}
