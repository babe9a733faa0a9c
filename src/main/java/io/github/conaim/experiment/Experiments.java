package io.github.conaim.experiment;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.stream.Collectors;

/**
 * An immutable catalogue of experiments by name: the thesis's six ({@link #thesis()}), and any of
 * one's own added with {@link #with}. The runs, sweeps and the command line look experiments up in
 * one; names are compared without regard to case.
 */
public final class Experiments {

    private static final Experiments THESIS = new Experiments(Experiment.thesis());

    private final Map<String, Experiment> byName;

    private Experiments(List<Experiment> experiments) {
        Map<String, Experiment> m = new LinkedHashMap<>();
        for (Experiment e : experiments) {
            Experiment old = m.putIfAbsent(key(e.name()), e);
            if (old != null) {
                throw new IllegalArgumentException("two experiments are named " + e.name()
                        + (old.isThesis() ? ", one of them the thesis's" : ""));
            }
        }
        this.byName = m;
    }

    private static String key(String name) {
        return name.trim().toUpperCase(Locale.ROOT);
    }

    /** @return the catalogue of the thesis's six, EXP01 to EXP06 */
    public static Experiments thesis() {
        return THESIS;
    }

    /**
     * @param more experiments to add
     * @return a catalogue holding these ones after this one's
     * @throws IllegalArgumentException if a name is taken
     */
    public Experiments with(Experiment... more) {
        return with(List.of(more));
    }

    /**
     * @param more experiments to add
     * @return a catalogue holding these ones after this one's
     * @throws IllegalArgumentException if a name is taken
     */
    public Experiments with(List<Experiment> more) {
        List<Experiment> all = new ArrayList<>(byName.values());
        all.addAll(more);
        return new Experiments(all);
    }

    /**
     * @param file a definition file ({@link ExperimentJson})
     * @return a catalogue holding the experiment it defines after this one's
     * @throws IllegalArgumentException one line naming the file and the field: a bad definition, or
     *                                  a name that is taken
     */
    public Experiments withDefinition(java.nio.file.Path file) {
        Experiment e = ExperimentJson.read(file);
        try {
            return with(e);
        } catch (IllegalArgumentException taken) {
            throw new IllegalArgumentException(file + ": field 'name': " + taken.getMessage());
        }
    }

    /** @return every experiment, in the order added */
    public List<Experiment> all() {
        return List.copyOf(byName.values());
    }

    /**
     * @param name an experiment's name, any case
     * @return the experiment so named
     */
    public Optional<Experiment> find(String name) {
        return Optional.ofNullable(byName.get(key(name)));
    }

    /**
     * Parses an experiment's name; the thesis's also as {@code "exp2"} or {@code "2"}.
     *
     * @param text the name
     * @return the experiment
     * @throws IllegalArgumentException naming the known experiments
     */
    public Experiment parse(String text) {
        Optional<Experiment> e = find(text);
        if (e.isPresent()) {
            return e.get();
        }
        try {
            return find(Experiment.parse(text).name()).orElseThrow();
        } catch (IllegalArgumentException | java.util.NoSuchElementException notThesis) {
            throw new IllegalArgumentException("unknown experiment '" + text + "'; known: "
                    + byName.values().stream().map(Experiment::name).collect(Collectors.joining(", ")));
        }
    }
}
