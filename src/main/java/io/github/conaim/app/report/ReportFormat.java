package io.github.conaim.app.report;

import io.github.conaim.app.report.AcrossSeeds.Estimate;
import java.math.BigDecimal;
import java.util.Locale;

/** How the reports print numbers: fixed decimals with {@code n/a} for what is not finite, and the thesis's own. */
final class ReportFormat {

    private ReportFormat() {
    }

    /** {@code 60.00 ± 14.14}, or {@code 60.00} for one seed, {@code n/a} for none. */
    static String estimateShort(Estimate e) {
        if (e.n() == 0 || Double.isNaN(e.mean())) {
            return "n/a";
        }
        return Double.isNaN(e.sd()) ? f2(e.mean()) : f2(e.mean()) + " ± " + f2(e.sd());
    }

    static String f0(double v) {
        return Double.isFinite(v) ? String.format(Locale.ROOT, "%.0f", v) : "n/a";
    }

    static String f1(double v) {
        return Double.isFinite(v) ? String.format(Locale.ROOT, "%.1f", v) : "n/a";
    }

    static String f2(double v) {
        return Double.isFinite(v) ? String.format(Locale.ROOT, "%.2f", v) : "n/a";
    }

    static String f3(double v) {
        return Double.isFinite(v) ? String.format(Locale.ROOT, "%.3f", v) : "n/a";
    }

    /** The thesis's numbers as printed there: {@code 365}, {@code 242.3}, {@code 1692.66}. */
    static String thesisNumber(double v) {
        return BigDecimal.valueOf(v).stripTrailingZeros().toPlainString();
    }
}
