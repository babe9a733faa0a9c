package io.github.conaim.app.cli;

import io.github.conaim.experiment.Experiment;
import io.github.conaim.learning.StateMode;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.List;
import java.util.Locale;

/** The values {@code --help} lists for options that are parsed by the library rather than as enums. */
final class Candidates {

    private Candidates() {
    }

    /** {@code EXP01 .. EXP06}. */
    static final class Experiments implements Iterable<String> {
        @Override
        public Iterator<String> iterator() {
            List<String> ids = new ArrayList<>();
            for (Experiment id : Experiment.thesis()) {
                ids.add(id.name());
            }
            return ids.iterator();
        }
    }

    /** The state modes as {@code --mode} spells them: {@code salience, sonar, salience-sonar, focus, …}. */
    static final class Modes implements Iterable<String> {
        @Override
        public Iterator<String> iterator() {
            List<String> modes = new ArrayList<>();
            for (StateMode m : StateMode.values()) {
                modes.add(m.name().toLowerCase(Locale.ROOT).replace('_', '-'));
            }
            return modes.iterator();
        }
    }
}
