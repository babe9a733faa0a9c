package io.github.conaim.coppelia;

/**
 * A failure of the CoppeliaSim body, in one line: nothing listening, a call CoppeliaSim refused
 * (its own message and the call's name), a call that timed out, or a scene without the robot.
 */
public class CoppeliaException extends IllegalStateException {

    private static final long serialVersionUID = 1L;

    /** @param message one line, naming the endpoint or the call */
    public CoppeliaException(String message) {
        super(message);
    }

    /**
     * @param message one line, naming the endpoint or the call
     * @param cause   what the transport reported
     */
    public CoppeliaException(String message, Throwable cause) {
        super(message, cause);
    }

    /** A connection that worked and stopped answering: CoppeliaSim quit or hangs. */
    public static final class Lost extends CoppeliaException {

        private static final long serialVersionUID = 1L;

        Lost(String message) {
            super(message);
        }
    }

    /** A call CoppeliaSim answered with an error ({@code {"err": ...}}). */
    public static final class Refused extends CoppeliaException {

        private static final long serialVersionUID = 1L;

        private final String call;
        private final String remoteMessage;

        Refused(String call, String remoteMessage) {
            super("CoppeliaSim refused " + call + ": " + remoteMessage);
            this.call = call;
            this.remoteMessage = remoteMessage;
        }

        /** @return the function called, e.g. {@code sim.getObject} */
        public String call() {
            return call;
        }

        /** @return CoppeliaSim's own message */
        public String remoteMessage() {
            return remoteMessage;
        }
    }
}
