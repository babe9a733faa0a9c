package io.github.conaim.core.io;

/**
 * Whether an optional dependency is on the class path, asked without loading or initialising any of
 * its classes: the one probe behind the plotting, graph-layout and CoppeliaSim entry points, which
 * say what to add instead of failing with a {@link NoClassDefFoundError}.
 */
public final class OptionalLibraries {

    private OptionalLibraries() {
    }

    /**
     * @param loader  the class loader to ask
     * @param classes fully qualified names of a class of each library
     * @return whether every class can be found by {@code loader}
     */
    public static boolean present(ClassLoader loader, String... classes) {
        try {
            for (String c : classes) {
                Class.forName(c, false, loader);
            }
            return true;
        } catch (ClassNotFoundException | LinkageError e) {
            return false;
        }
    }
}
