package io.github.conaim.coppelia;

/**
 * The values of the constants of CoppeliaSim's {@code sim} API that this package passes over the
 * remote API (where a Lua script would write {@code sim.intparam_program_version}).
 */
final class SimConstants {

    static final int INTPARAM_PROGRAM_VERSION = 1;
    static final int FLOATPARAM_SIMULATION_TIME_STEP = 1;
    static final int STRINGPARAM_RESOURCESDIR = 141;
    static final int SIMULATION_STOPPED = 0;
    static final int HANDLE_WORLD = -1;
    static final int HANDLE_ALL = -2;
    static final int PRIMITIVESHAPE_CUBOID = 3;
    static final int PRIMITIVESHAPE_CYLINDER = 5;
    static final int SHAPEINTPARAM_STATIC = 3003;
    static final int SHAPEINTPARAM_RESPONDABLE = 3004;
    /** Collidable (1), measurable (2) and detectable by every proximity sensor (496). */
    static final int SPECIALPROPERTY_COLLIDABLE_MEASURABLE_DETECTABLE = 1 | 2 | 496;
    static final int COLORCOMPONENT_AMBIENT_DIFFUSE = 0;
    static final int SCRIPTTYPE_SIMULATION = 1;
    /** The first CoppeliaSim of protocol version 2, as {@code intparam_program_version} gives it. */
    static final int FIRST_VERSION = 40600;

    private SimConstants() {
    }

    /** @return e.g. {@code 4.6.0} for 40600 */
    static String version(long number) {
        return (number / 10000) + "." + (number / 100 % 100) + "." + (number % 100);
    }
}
