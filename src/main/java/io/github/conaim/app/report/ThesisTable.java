package io.github.conaim.app.report;

import io.github.conaim.app.report.AcrossSeeds.Estimate;
import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.Experiment;
import io.github.conaim.experiment.thesis.ThesisMeasure;
import io.github.conaim.experiment.thesis.ThesisReference;
import io.github.conaim.learning.Action;
import io.github.conaim.learning.StateMode;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;

/**
 * The thesis's results table (§7.5, SPEC §7) with our numbers beside its own: rows EXP02, EXP05,
 * EXP03, EXP06; columns Salience, Sonar, Salience + Sonar and non-attentive (the baseline
 * experiment of the row's scene).
 */
final class ThesisTable {

    /** Row order of SPEC §7. */
    static final List<Experiment> ROWS = List.of(Experiment.EXP02, Experiment.EXP05, Experiment.EXP03,
            Experiment.EXP06);
    /** Column order of SPEC §7. */
    static final List<String> COLUMNS = List.of(StateMode.SALIENCE.name(), StateMode.SONAR.name(),
            StateMode.SALIENCE_SONAR.name(), ThesisReference.NON_ATTENTIVE);

    /**
     * One cell.
     *
     * @param column        its column
     * @param configuration the configuration it measures
     * @param measure       what is counted and the thesis's value
     * @param ours          our estimate across seeds, empty when the configuration has no complete run
     */
    record Cell(String column, Configuration configuration, ThesisMeasure measure, Optional<Estimate> ours) {

        double thesis() {
            return measure.thesisValue();
        }

        boolean measured() {
            return ours.isPresent() && !Double.isNaN(ours.get().mean());
        }

        double mean() {
            return ours.map(Estimate::mean).orElse(Double.NaN);
        }

        String heading() {
            return ThesisMeasure.columnHeading(column);
        }
    }

    /**
     * One row.
     *
     * @param experiment the attentive experiment
     * @param cells      its cells in column order
     */
    record Row(Experiment experiment, List<Cell> cells) {

        /** @return e.g. {@code rotate towards winner} */
        String actionLabel() {
            for (Action a : experiment.actions().asList()) {
                if (a.needsWinner()) {
                    return a.name().toLowerCase(Locale.ROOT).replace('_', ' ');
                }
            }
            return "?";
        }

        List<Cell> measuredCells() {
            return cells.stream().filter(Cell::measured).toList();
        }

        Optional<Cell> cell(String column) {
            return cells.stream().filter(c -> c.column().equals(column)).findFirst();
        }
    }

    private ThesisTable() {
    }

    /** @return the rows, with our estimates where {@code summaries} has the configuration */
    static List<Row> rows(Map<Configuration, ConfigurationSummary> summaries) {
        List<Row> rows = new ArrayList<>();
        for (Experiment e : ROWS) {
            List<Cell> cells = new ArrayList<>();
            for (String column : COLUMNS) {
                Configuration c = column.equals(ThesisReference.NON_ATTENTIVE)
                        ? new Configuration(e.baseline(), StateMode.SONAR)
                        : new Configuration(e, StateMode.valueOf(column));
                ThesisMeasure m = ThesisMeasure.of(c).orElseThrow(
                        () -> new IllegalStateException("the thesis table has no value for " + c));
                ConfigurationSummary s = summaries.get(c);
                cells.add(new Cell(column, c, m, s == null ? Optional.empty() : s.measure()));
            }
            rows.add(new Row(e, List.copyOf(cells)));
        }
        return rows;
    }
}
