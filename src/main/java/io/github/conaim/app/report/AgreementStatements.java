package io.github.conaim.app.report;

import static io.github.conaim.app.report.ReportFormat.f2;
import static io.github.conaim.app.report.ReportFormat.f3;
import static io.github.conaim.app.report.ReportFormat.thesisNumber;

import io.github.conaim.app.report.ThesisTable.Cell;
import io.github.conaim.app.report.ThesisTable.Row;
import io.github.conaim.learning.StateMode;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;

/**
 * The statements of the reproduction report's "What agrees and what does not" section, each
 * computed from a row of the thesis table ({@link ThesisTable}) and the thesis's values: the order
 * of the columns, whether the salience mode turns towards the winner most, and the magnitudes.
 */
final class AgreementStatements {

    private AgreementStatements() {
    }

    static String ordering(Row r) {
        String what = "**" + r.experiment() + "** (" + r.actionLabel() + "): ";
        List<Cell> measured = r.measuredCells();
        List<String> notRun = r.cells().stream().filter(c -> !c.measured()).map(Cell::heading).toList();
        if (measured.size() < 2) {
            return what + "cannot be checked: " + (measured.isEmpty() ? "no column has runs"
                    : "only " + measured.get(0).heading() + " has runs") + ".";
        }
        List<Cell> byThesis = new ArrayList<>(measured);
        byThesis.sort(Comparator.comparingDouble(Cell::thesis).reversed());
        List<Cell> byOurs = new ArrayList<>(measured);
        byOurs.sort(Comparator.comparingDouble(Cell::mean).reversed());
        int agree = 0;
        int pairs = 0;
        List<String> outOfOrder = new ArrayList<>();
        for (int i = 0; i < byThesis.size(); i++) {
            for (int j = i + 1; j < byThesis.size(); j++) {
                Cell hi = byThesis.get(i);
                Cell lo = byThesis.get(j);
                pairs++;
                boolean same = Math.signum(hi.thesis() - lo.thesis()) == Math.signum(hi.mean() - lo.mean());
                if (same) {
                    agree++;
                } else {
                    outOfOrder.add(hi.heading() + " " + f2(hi.mean()) + " vs " + lo.heading() + " " + f2(lo.mean()));
                }
            }
        }
        StringBuilder sb = new StringBuilder(what);
        sb.append("the thesis's order ").append(order(byThesis, Cell::thesis, true)).append(agree == pairs
                ? " **holds**" : " **does not hold**").append(" in ours, ").append(order(byOurs, Cell::mean, false))
                .append(" (").append(agree).append(" of ").append(pairs).append(" pairs in the thesis's order");
        if (!outOfOrder.isEmpty()) {
            sb.append("; out of order: ").append(String.join(", ", outOfOrder));
        }
        sb.append(')');
        if (!notRun.isEmpty()) {
            sb.append("; compared without ").append(String.join(", ", notRun)).append(", which ")
                    .append(notRun.size() == 1 ? "has" : "have").append(" no runs");
        }
        return sb.append('.').toString();
    }

    /** "A > B = C" over cells sorted by {@code value}, descending; with the values when {@code plain} is false. */
    private static String order(List<Cell> sorted, java.util.function.ToDoubleFunction<Cell> value, boolean plain) {
        StringBuilder sb = new StringBuilder();
        for (int i = 0; i < sorted.size(); i++) {
            Cell c = sorted.get(i);
            if (i > 0) {
                sb.append(value.applyAsDouble(sorted.get(i - 1)) == value.applyAsDouble(c) ? " = " : " > ");
            }
            sb.append(c.heading());
            if (!plain) {
                sb.append(" (").append(f2(value.applyAsDouble(c))).append(')');
            }
        }
        return sb.toString();
    }

    static String salienceMost(Row r) {
        String col = StateMode.SALIENCE.name();
        Cell salience = r.cell(col).orElseThrow();
        double thesisMax = r.cells().stream().mapToDouble(Cell::thesis).max().orElse(Double.NaN);
        boolean thesisSays = salience.thesis() == thesisMax
                && r.cells().stream().filter(c -> c.thesis() == thesisMax).count() == 1;
        String thesisPart = "in the thesis " + (thesisSays ? "yes" : "no") + " (Salience " + thesisNumber(salience.thesis())
                + ", next " + nextBest(r.cells(), salience, Cell::thesis, true) + ")";
        String what = "**" + r.experiment() + "**: ";
        List<Cell> measured = r.measuredCells();
        if (!salience.measured() || measured.size() < 2) {
            return what + thesisPart + "; ours cannot be checked: "
                    + (!salience.measured() ? "Salience has no runs" : "no other column has runs") + ".";
        }
        double oursMax = measured.stream().mapToDouble(Cell::mean).max().orElse(Double.NaN);
        boolean ours = salience.mean() == oursMax && measured.stream().filter(c -> c.mean() == oursMax).count() == 1;
        return what + thesisPart + "; ours **" + (ours ? "yes" : "no") + "** (Salience " + f2(salience.mean())
                + ", next " + nextBest(measured, salience, Cell::mean, false) + ")"
                + (ours == thesisSays ? ": agrees." : ": differs.");
    }

    private static String nextBest(List<Cell> cells, Cell except, java.util.function.ToDoubleFunction<Cell> value,
            boolean thesis) {
        return cells.stream().filter(c -> c != except).max(Comparator.comparingDouble(value))
                .map(c -> c.heading() + " " + (thesis ? thesisNumber(value.applyAsDouble(c))
                        : f2(value.applyAsDouble(c))))
                .orElse("none");
    }

    static String ratios(List<Row> rows) {
        Map<String, Double> ratios = new TreeMap<>();
        for (Row r : rows) {
            for (Cell c : r.cells()) {
                if (c.measured()) {
                    ratios.put(c.configuration().slug() + " " + c.measure().label(), c.mean() / c.thesis());
                }
            }
        }
        if (ratios.isEmpty()) {
            return "No configuration of the thesis's table has runs: no magnitude to compare.";
        }
        Map.Entry<String, Double> min = ratios.entrySet().stream().min(Map.Entry.comparingByValue()).orElseThrow();
        Map.Entry<String, Double> max = ratios.entrySet().stream().max(Map.Entry.comparingByValue()).orElseThrow();
        long within = ratios.values().stream().filter(v -> v >= 0.5 && v <= 2.0).count();
        return "Our counts are between " + f3(min.getValue()) + "× (" + min.getKey() + ") and " + f3(max.getValue())
                + "× (" + max.getKey() + ") the thesis's; " + within + " of " + ratios.size()
                + " measured configurations are within a factor of 2 of it.";
    }
}
