package io.github.conaim.app.report;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.lang.reflect.Constructor;
import java.lang.reflect.InvocationTargetException;
import java.lang.reflect.Method;
import java.net.URISyntaxException;
import java.net.URL;
import java.net.URLClassLoader;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/**
 * The report entry points and the CLI's report commands without XChart on the class path: the
 * library's classes are loaded again, child first, by a loader that refuses {@code org.knowm.*},
 * as a library user's build without the optional dependency would.
 */
class PlottingTest {

    /** Loads this project's classes itself and refuses XChart's; everything else comes from the parent. */
    static final class WithoutXChart extends URLClassLoader {

        WithoutXChart(URL classes, ClassLoader parent) {
            super(new URL[] {classes}, parent);
        }

        @Override
        protected Class<?> loadClass(String name, boolean resolve) throws ClassNotFoundException {
            synchronized (getClassLoadingLock(name)) {
                if (name.startsWith("org.knowm.")) {
                    throw new ClassNotFoundException(name + " (hidden from this test)");
                }
                if (!name.startsWith("io.github.conaim.")) {
                    return super.loadClass(name, resolve);
                }
                Class<?> c = findLoadedClass(name);
                if (c == null) {
                    c = findClass(name);
                }
                if (resolve) {
                    resolveClass(c);
                }
                return c;
            }
        }
    }

    private static WithoutXChart loader;

    @TempDir
    Path dir;

    @BeforeAll
    static void hideXChart() throws URISyntaxException, IOException {
        URL classes = Plotting.class.getProtectionDomain().getCodeSource().getLocation();
        assertTrue(Files.isDirectory(Path.of(classes.toURI())), "the main classes as a folder: " + classes);
        loader = new WithoutXChart(classes, PlottingTest.class.getClassLoader());
    }

    @AfterAll
    static void close() throws IOException {
        loader.close();
    }

    private static Class<?> hidden(String simpleName) throws ClassNotFoundException {
        Class<?> c = Class.forName("io.github.conaim.app.report." + simpleName, false, loader);
        assertNotSame(c, Class.forName(c.getName()), "loaded again, apart from the test's own");
        return c;
    }

    /** Asserts that {@code call} fails with the one message, as the hidden world's UnavailableException. */
    private static void assertMissing(String entry, Executable call) {
        InvocationTargetException e = assertThrows(InvocationTargetException.class, call::run, entry);
        Throwable cause = e.getCause();
        assertEquals(Plotting.UnavailableException.class.getName(), cause.getClass().getName(), entry + ": " + cause);
        assertTrue(cause instanceof IllegalStateException, entry);
        assertEquals(Plotting.MISSING, cause.getMessage(), entry);
    }

    @FunctionalInterface
    private interface Executable {
        void run() throws ReflectiveOperationException;
    }

    private static Method method(Class<?> c, String name) {
        for (Method m : c.getMethods()) {
            if (m.getName().equals(name)) {
                return m;
            }
        }
        throw new AssertionError(c + " has no public method " + name);
    }

    @Test
    void withXChartThereIsNothingToReport() {
        assertTrue(Plotting.available());
        Plotting.require();
    }

    @Test
    void theProbeSeesTheHiddenLoaderWithoutXChart() throws ReflectiveOperationException {
        assertFalse((Boolean) hidden("Plotting").getMethod("available").invoke(null));
        assertTrue(Plotting.present(PlottingTest.class.getClassLoader()));
        assertFalse(Plotting.present(loader));
    }

    @Test
    void everyEntryPointThatDrawsSaysWhatIsMissing() throws ReflectiveOperationException, IOException {
        Path md = dir.resolve("report.md");
        Path png = dir.resolve("p.png");
        Class<?> plots = hidden("Plots");
        assertMissing("Plots.rewardCurve", () -> method(plots, "rewardCurve").invoke(null, "t", List.of(), 1, png));
        assertMissing("Plots.actionCurves", () -> method(plots, "actionCurves").invoke(null, "t", List.of(), 1, png));
        assertMissing("Plots.attention", () -> method(plots, "attention").invoke(null, "t", List.of(), png));
        Class<?> validation = hidden("ValidationPlots");
        assertMissing("ValidationPlots.map", () -> method(validation, "map").invoke(null, "t", null, null, png));
        assertMissing("ValidationPlots.course", () -> method(validation, "course").invoke(null, "t", List.of(), null,
                png));
        Constructor<?> renderer = hidden("XChartTrajectoryRenderer").getConstructor();
        assertMissing("new XChartTrajectoryRenderer()", renderer::newInstance);
        Class<?> reproduction = hidden("ReproductionReport");
        Class<?> trajectories = hidden("TrajectoryRenderer");
        assertMissing("ReproductionReport.write", () -> reproduction.getMethod("write", List.class, Path.class,
                trajectories).invoke(null, List.of(dir), md, null));
        assertMissing("ProfilesReport.write", () -> hidden("ProfilesReport").getMethod("write", List.class,
                String.class, Path.class, trajectories).invoke(null, List.of(), "report", md, null));
        assertMissing("EffectPlot.write", () -> method(hidden("EffectPlot"), "write").invoke(null, png, "t", "a",
                List.of(), List.of(), List.of()));
        assertMissing("SensitivityReport.write", () -> method(hidden("SensitivityReport"), "write").invoke(null, null,
                md, "sweep"));
        try (var files = Files.list(dir)) {
            assertEquals(0, files.count(), "nothing written");
        }
    }

    private static CliResult cli(String... args) throws ReflectiveOperationException {
        Class<?> cli = Class.forName("io.github.conaim.app.cli.ConaimCli", false, loader);
        CommandLine cl = (CommandLine) cli.getMethod("commandLine").invoke(null);
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        cl.setOut(new PrintWriter(out, true));
        cl.setErr(new PrintWriter(err, true));
        int exit = cl.execute(args);
        return new CliResult(exit, out.toString(), err.toString());
    }

    private record CliResult(int exit, String out, String err) {
    }

    @Test
    void theReportCommandsPrintTheOneLineAndExit2() throws ReflectiveOperationException, IOException {
        Path results = Files.createDirectories(dir.resolve("results"));
        List<List<String>> commands = List.of(
                List.of("report", results.toString(), "--report", dir.resolve("r.md").toString()),
                List.of("validate", "--out", dir.resolve("val").toString()),
                List.of("reproduce", "--quick", "--only", "EXP01", "--out", dir.resolve("rep").toString()),
                List.of("sweep", "docs/study/design.json", "--out", dir.resolve("sw").toString(), "--report",
                        dir.resolve("s.md").toString()));
        for (List<String> args : commands) {
            CliResult r = cli(args.toArray(String[]::new));
            assertEquals(2, r.exit(), args + ": " + r.err());
            assertEquals("conaim: " + Plotting.MISSING + System.lineSeparator(), r.err(), args.toString());
        }
        try (var files = Files.list(dir)) {
            assertEquals(List.of(results), files.toList(), "no run was made, no folder made");
        }
        // what needs no plot still works: the jobs of a reproduction
        CliResult jobs = cli("reproduce", "--list-jobs", "--only", "EXP01", "--seeds", "1", "--out",
                dir.resolve("rep").toString());
        assertEquals(0, jobs.exit(), jobs.err());
        assertTrue(jobs.out().startsWith("scripts/conaim run EXP01 "), jobs.out());
    }
}
