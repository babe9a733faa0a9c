package io.github.conaim.app.designdoc;

/**
 * Whether the optional graph-layout library, Eclipse ELK, is on the class path: {@link MindGraphPng}
 * calls {@link #require()} first, so that a library user without it gets one clear message rather
 * than a {@link NoClassDefFoundError} from inside the layout. This class itself uses no ELK type.
 */
public final class Elk {

    /** The message of a missing ELK. */
    public static final String MISSING = "drawing a design graph needs org.eclipse.elk:org.eclipse.elk.alg.layered"
            + " and org.eclipse.elk:org.eclipse.elk.core on the class path (optional dependencies of conaim-cst);"
            + " add them to your build";

    private static final String PROBE = "org.eclipse.elk.alg.layered.LayeredLayoutProvider";
    private static final boolean AVAILABLE = present(Elk.class.getClassLoader());

    private Elk() {
    }

    /** @return whether ELK can be loaded by the class loader of the design classes */
    public static boolean available() {
        return AVAILABLE;
    }

    /** @throws IllegalStateException with {@link #MISSING} if ELK is not on the class path */
    public static void require() {
        if (!AVAILABLE) {
            throw new IllegalStateException(MISSING);
        }
    }

    static boolean present(ClassLoader loader) {
        return io.github.conaim.core.io.OptionalLibraries.present(loader, PROBE);
    }
}
