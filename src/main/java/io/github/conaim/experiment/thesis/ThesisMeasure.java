package io.github.conaim.experiment.thesis;

import io.github.conaim.experiment.Configuration;
import io.github.conaim.learning.Action;
import io.github.conaim.learning.StateMode;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import java.util.stream.Collectors;

/**
 * What the thesis's results table (§7.5, SPEC §7) counts for a configuration, and its value there.
 *
 * <p>For an attentive agent the table gives the mean test count of its rotate action (towards the
 * winner in EXP02/EXP05, away from it in EXP03/EXP06). For the non-attentive column, whose agent has
 * no rotate action, we count its turns: TURN_LEFT + TURN_RIGHT <b>[resolution]</b>; the thesis
 * prints the same non-attentive value in the rows of both attentive experiments of a scene, and so
 * do we (EXP01 for the static scene, EXP04 for the dynamic one).
 *
 * @param configuration the configuration
 * @param column        the table's column: a state mode name or {@link ThesisReference#NON_ATTENTIVE}
 * @param actions       the actions whose mean test counts are summed
 * @param thesisValue   the thesis's number
 */
public record ThesisMeasure(Configuration configuration, String column, List<Action> actions, double thesisValue) {

    /** Copies the actions. */
    public ThesisMeasure {
        actions = List.copyOf(actions);
    }

    /** @return the thesis's measure of {@code c}, if the table has one */
    public static Optional<ThesisMeasure> of(Configuration c) {
        List<Action> counted = new ArrayList<>();
        String column;
        if (c.experiment().attentive()) {
            column = c.mode().name();
            for (Action a : c.experiment().actions().asList()) {
                if (a.needsWinner()) {
                    counted.add(a);
                }
            }
        } else {
            column = ThesisReference.NON_ATTENTIVE;
            for (Action a : c.experiment().actions().asList()) {
                if (a.isTurn()) {
                    counted.add(a);
                }
            }
        }
        return ThesisReference.testActionCount(c.experiment().name(), column)
                .map(v -> new ThesisMeasure(c, column, counted, v));
    }

    /** @return e.g. {@code ROTATE_TOWARDS_WINNER} or {@code TURN_LEFT+TURN_RIGHT} */
    public String label() {
        return actions.stream().map(Action::name).collect(Collectors.joining("+"));
    }

    /** @return the column's heading as in SPEC §7: Salience, Sonar, Salience + Sonar, non-attentive */
    public static String columnHeading(String column) {
        if (column.equals(ThesisReference.NON_ATTENTIVE)) {
            return "non-attentive";
        }
        return switch (StateMode.valueOf(column)) {
            case SALIENCE -> "Salience";
            case SONAR -> "Sonar";
            case SALIENCE_SONAR -> "Salience + Sonar";
            case FOCUS -> "Focus (beyond the thesis)";
            case FOCUS_WINNER_CLEARANCE -> "Focus × winner clearance (beyond the thesis)";
            case FOCUS_SALIENCE -> "Focus × winner salience (beyond the thesis)";
            case SONAR_SECTORS -> "Sonar sectors (beyond the thesis)";
            case SONAR_NEAREST -> "Nearest sonar (beyond the thesis)";
            case SALIENT_CLEARANCE -> "Most salient direction × clearance (beyond the thesis)";
        };
    }

    /** @return the measured counterpart: the sum of the counted actions' mean test counts */
    public double measured(TestCounts r) {
        if (!r.configuration().equals(configuration)) {
            throw new IllegalArgumentException("a measure of " + configuration + " applied to " + r.configuration());
        }
        double sum = 0;
        for (Action a : actions) {
            sum += r.meanTestActionCount(a);
        }
        return sum;
    }

    @Override
    public String toString() {
        return String.format(Locale.ROOT, "%s %s: thesis %s", configuration, label(), thesisValue);
    }

    /**
     * What {@link #measured} reads of a run: its configuration and its mean test count of an action
     * ({@code io.github.conaim.experiment.results.RunResult} is one).
     */
    public interface TestCounts {

        /** @return the configuration run */
        Configuration configuration();

        /**
         * @param action an action of the configuration's set
         * @return its mean count over the test runs (NaN without test runs)
         */
        double meanTestActionCount(Action action);
    }
}
