package io.github.conaim.coppelia;

import java.time.Duration;
import java.util.List;
import java.util.Objects;
import java.util.regex.Pattern;

/**
 * A connection to CoppeliaSim's ZeroMQ remote API, protocol version 2 (CoppeliaSim 4.6 and later):
 * every {@link #call} is one request {@code {func, args, uuid, ver, lang, argsL}} on a REQ socket,
 * CBOR-encoded, answered by {@code {ret: [...]}} or {@code {err: "..."}}; a server that answers
 * {@code {func: "_*wait*_"}} (a step still to come) is sent {@code _*executed*_} until it answers,
 * one that answers {@code _*repeat*_} (busy with another client) is sent the request again, and a
 * callback the server asks for is answered {@code _*executed*_} with no return values (this client
 * registers none).
 *
 * <p>{@link #connect} waits at most {@link Timeouts#connect()} for CoppeliaSim to answer, so that
 * with nothing listening the failure is one line within a few seconds; every later reply is
 * awaited at most {@link Timeouts#call()}. A connection that timed out is closed: its REQ socket cannot send again.
 * Not thread-safe.
 */
public interface RemoteApi extends AutoCloseable {

    /** CoppeliaSim's default endpoint. */
    String DEFAULT_ENDPOINT = "tcp://localhost:23000";
    /** The protocol version this client speaks. */
    int PROTOCOL_VERSION = 2;
    /** The language this client names in its requests. */
    String LANGUAGE = "java";

    /**
     * How long to wait for replies.
     *
     * @param connect the first reply (nothing listening is reported after it)
     * @param call    every later reply
     */
    record Timeouts(Duration connect, Duration call) {

        /** Three seconds to connect, thirty for a call (loading a model or a scene may take seconds). */
        public static final Timeouts DEFAULT = new Timeouts(Duration.ofSeconds(3), Duration.ofSeconds(30));

        /** @throws IllegalArgumentException when a timeout is not positive */
        public Timeouts {
            Objects.requireNonNull(connect, "connect");
            Objects.requireNonNull(call, "call");
            if (connect.isNegative() || connect.isZero() || call.isNegative() || call.isZero()) {
                throw new IllegalArgumentException("timeouts must be positive, got " + connect + " and " + call);
            }
        }
    }

    /**
     * Calls a function of CoppeliaSim's API, e.g. {@code call("sim.getObject", "/PioneerP3DX")}.
     * Arguments are numbers, booleans, strings, {@code null}, lists and maps of them, {@code double[]}
     * and {@code byte[]}.
     *
     * @return the return values, in order (empty when there are none)
     * @throws CoppeliaException.Refused when CoppeliaSim answers with an error, naming the call and its message
     * @throws CoppeliaException         when no reply comes in time, naming the call and the endpoint
     */
    List<Object> call(String func, Object... args);

    /** @return CoppeliaSim's version number as {@code sim.intparam_program_version} gives it, e.g. 40600 for 4.6.0 */
    long version();

    /** @return the endpoint, e.g. {@code tcp://localhost:23000} */
    String endpoint();

    /** @return the request/reply exchanges so far, wait and repeat exchanges included */
    long roundTrips();

    /** Tells the server this client leaves ({@code _*end*_}, if the connection still works) and closes the socket. */
    @Override
    void close();

    /**
     * Connects to CoppeliaSim's remote API and asks its version
     * ({@code sim.getInt32Param(sim.intparam_program_version)}), until it answers or
     * {@link Timeouts#connect()} has passed.
     *
     * @param endpoint {@code tcp://HOST:PORT}
     * @throws IllegalArgumentException when the endpoint is not {@code tcp://HOST:PORT}
     * @throws CoppeliaLibraries.UnavailableException when JeroMQ or Jackson's CBOR format is missing
     * @throws CoppeliaException in one line when nothing answers in time
     */
    static RemoteApi connect(String endpoint, Timeouts timeouts) {
        requireEndpoint(endpoint);
        Objects.requireNonNull(timeouts, "timeouts");
        CoppeliaLibraries.require();
        return new ZmqRemoteApi(endpoint, timeouts);
    }

    /**
     * @return {@code endpoint}
     * @throws IllegalArgumentException when it is not {@code tcp://HOST:PORT} with a port in 1..65535
     */
    static String requireEndpoint(String endpoint) {
        Objects.requireNonNull(endpoint, "endpoint");
        java.util.regex.Matcher m = ENDPOINT.matcher(endpoint);
        if (!m.matches() || Integer.parseInt(m.group(2)) < 1 || Integer.parseInt(m.group(2)) > 65535) {
            throw new IllegalArgumentException("a CoppeliaSim endpoint is tcp://HOST:PORT (e.g. " + DEFAULT_ENDPOINT
                    + "), got '" + endpoint + "'");
        }
        return endpoint;
    }

    /** {@code tcp://HOST:PORT}, HOST a name, an IPv4 address or a bracketed IPv6 one. */
    Pattern ENDPOINT = Pattern.compile("tcp://([A-Za-z0-9._-]+|\\[[0-9A-Fa-f:.]+\\]):([0-9]{1,5})");
}
