package io.github.conaim.coppelia;

/**
 * Whether the optional libraries of the CoppeliaSim body, JeroMQ and Jackson's CBOR format, are on
 * the class path. {@link RemoteApi#connect} calls {@link #require()} first, so a library user
 * without them gets one line naming what to add rather than a {@link NoClassDefFoundError}. This
 * class itself uses no type of either.
 */
public final class CoppeliaLibraries {

    /** The message of a missing library. */
    public static final String MISSING = "the CoppeliaSim body needs org.zeromq:jeromq and"
            + " com.fasterxml.jackson.dataformat:jackson-dataformat-cbor on the class path (optional dependencies of"
            + " conaim-cst); add them to your build";

    private static final String[] PROBES = {"org.zeromq.ZMQ", "com.fasterxml.jackson.dataformat.cbor.CBORFactory"};

    private static final boolean AVAILABLE = present(CoppeliaLibraries.class.getClassLoader());

    private CoppeliaLibraries() {
    }

    /** Thrown when a library of the CoppeliaSim body is missing. */
    public static final class UnavailableException extends IllegalStateException {

        private static final long serialVersionUID = 1L;

        UnavailableException() {
            super(MISSING);
        }
    }

    /** @return whether both libraries can be loaded */
    public static boolean available() {
        return AVAILABLE;
    }

    /** @throws UnavailableException with {@link #MISSING} when one is missing */
    public static void require() {
        if (!AVAILABLE) {
            throw new UnavailableException();
        }
    }

    static boolean present(ClassLoader loader) {
        return io.github.conaim.core.io.OptionalLibraries.present(loader, PROBES);
    }
}
