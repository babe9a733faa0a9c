package io.github.conaim.app.report;

/**
 * Whether the optional plotting library, XChart, is on the class path. The report entry points that
 * draw ({@link ReproductionReport#write}, {@link ProfilesReport#write}, {@link ValidationReport#write},
 * {@link SensitivityReport#write}, {@link Plots}, {@link ValidationPlots},
 * {@link XChartTrajectoryRenderer}) call {@link #require()} first, so that a library user without
 * XChart gets one clear message rather than a {@link NoClassDefFoundError} from deep inside a plot.
 * This class itself uses no XChart type.
 */
public final class Plotting {

    /** The message of a missing XChart. */
    public static final String MISSING = "plotting needs org.knowm.xchart:xchart on the class path"
            + " (optional dependency of conaim-cst); add it to your build";

    /** A class of XChart's that every plot uses. */
    private static final String PROBE = "org.knowm.xchart.XYChart";

    /** Looked up once, without initialising the class. */
    private static final boolean AVAILABLE = present(Plotting.class.getClassLoader());

    private Plotting() {
    }

    /** Thrown by the report entry points when XChart is not on the class path. */
    public static final class UnavailableException extends IllegalStateException {

        private static final long serialVersionUID = 1L;

        UnavailableException() {
            super(MISSING);
        }
    }

    /** @return whether XChart can be loaded by the class loader of the report classes */
    public static boolean available() {
        return AVAILABLE;
    }

    /** @throws UnavailableException with {@link #MISSING} if XChart is not on the class path */
    public static void require() {
        if (!AVAILABLE) {
            throw new UnavailableException();
        }
    }

    static boolean present(ClassLoader loader) {
        return io.github.conaim.core.io.OptionalLibraries.present(loader, PROBE);
    }
}
