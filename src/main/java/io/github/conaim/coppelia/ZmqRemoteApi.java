package io.github.conaim.coppelia;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.dataformat.cbor.databind.CBORMapper;
import java.io.IOException;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.UUID;
import org.zeromq.SocketType;
import org.zeromq.ZContext;
import org.zeromq.ZMQ;

/** {@link RemoteApi} over a JeroMQ REQ socket with Jackson's CBOR format. */
final class ZmqRemoteApi implements RemoteApi {

    /** What the server asks when a step is still to come: answer {@link #EXECUTED}. */
    static final String WAIT = "_*wait*_";
    /** What the server asks when it is busy with another client: send the request again. */
    static final String REPEAT = "_*repeat*_";
    /** The client's answer to a wait or a callback. */
    static final String EXECUTED = "_*executed*_";
    /** The client's last request: it leaves. */
    static final String END = "_*end*_";

    private static final ObjectMapper CBOR = new CBORMapper();
    /** How many wait or repeat answers one call may get before it is given up (a server in a loop). */
    private static final int MAX_EXCHANGES = 1_000_000;
    /** The question {@link #probe()} asks: {@code sim.getInt32Param(sim.intparam_program_version)}. */
    static final String PROBE = "sim.getInt32Param";
    private static final long PROBE_SLICE_MS = 250;

    private final String endpoint;
    private final Timeouts timeouts;
    private final String uuid = UUID.randomUUID().toString();
    /** One context for every connection of the process; a connection's socket is its own. */
    private static ZContext shared;
    private ZMQ.Socket socket;
    private final long version;
    private boolean answered;
    private long roundTrips;

    ZmqRemoteApi(String endpoint, Timeouts timeouts) {
        this.endpoint = endpoint;
        this.timeouts = timeouts;
        this.version = probe();
    }

    /**
     * Asks CoppeliaSim's version until it answers or the connect timeout has passed, each try on a
     * new socket (a REQ socket that got no answer cannot send again; and a socket's first connection
     * on a busy machine has been seen to hang where a second one goes through). The question is
     * idempotent, so asking it twice is harmless.
     */
    private long probe() {
        long deadline = System.nanoTime() + timeouts.connect().toNanos();
        int slice = millis(Math.min(PROBE_SLICE_MS, timeouts.connect().toMillis()));
        while (true) {
            socket = context().createSocket(SocketType.REQ);
            socket.setLinger(0);
            socket.setSendTimeOut(slice);
            socket.setReceiveTimeOut(slice);
            socket.connect(endpoint);
            Map<String, Object> req = request(PROBE, List.of(SimConstants.INTPARAM_PROGRAM_VERSION));
            try {
                byte[] bytes = CBOR.writeValueAsBytes(req);
                if (socket.send(bytes, 0)) {
                    byte[] raw = socket.recv(0);
                    if (raw != null) {
                        roundTrips++;
                        answered = true;
                        socket.setReceiveTimeOut(millis(timeouts.call().toMillis()));
                        socket.setSendTimeOut(millis(timeouts.call().toMillis()));
                        return versionIn(decode(PROBE, raw));
                    }
                }
            } catch (IOException e) {
                throw new IllegalStateException("cannot encode " + PROBE, e);
            }
            closeSocket();
            if (System.nanoTime() >= deadline) {
                throw new CoppeliaException(noCoppeliaSim(endpoint));
            }
        }
    }

    private long versionIn(Map<String, Object> reply) {
        Object ret = reply.get("ret");
        if (ret instanceof List<?> l && !l.isEmpty() && l.get(0) instanceof Number n) {
            return n.longValue();
        }
        if (reply.containsKey("err")) {
            throw new CoppeliaException.Refused(PROBE, String.valueOf(reply.get("err")));
        }
        throw fail(PROBE, "CoppeliaSim at " + endpoint + " answered " + PROBE + " with " + reply + ", not a version");
    }

    @Override
    public long version() {
        return version;
    }

    private static synchronized ZContext context() {
        if (shared == null) {
            shared = new ZContext(1);
        }
        return shared;
    }

    private static int millis(long ms) {
        return (int) Math.min(Integer.MAX_VALUE, Math.max(1, ms));
    }

    @Override
    public String endpoint() {
        return endpoint;
    }

    @Override
    public long roundTrips() {
        return roundTrips;
    }

    @Override
    public List<Object> call(String func, Object... args) {
        java.util.Objects.requireNonNull(func, "func");
        List<Object> argList = new ArrayList<>(args == null ? java.util.Collections.singletonList(null) : Arrays.asList(args));
        Map<String, Object> reply = exchange(func, request(func, argList));
        for (int n = 0; reply.containsKey("func"); n++) {
            if (n > MAX_EXCHANGES) {
                throw fail(func, "CoppeliaSim at " + endpoint + " kept answering " + reply.get("func") + " to " + func);
            }
            Object asked = reply.get("func");
            if (REPEAT.equals(asked)) {
                reply = exchange(func, request(func, argList));
            } else {
                // a wait, or a callback this client does not register: nothing to return
                reply = exchange(func, request(EXECUTED, List.of()));
            }
        }
        if (reply.containsKey("err")) {
            throw new CoppeliaException.Refused(func, String.valueOf(reply.get("err")));
        }
        Object ret = reply.get("ret");
        if (ret instanceof List<?> list) {
            return new ArrayList<>(list);
        }
        if (ret == null || ret instanceof Map<?, ?> m && m.isEmpty()) {
            return List.of(); // an empty Lua table is encoded as an empty map
        }
        throw fail(func, "CoppeliaSim at " + endpoint + " answered " + func + " with a 'ret' that is not an array: " + ret);
    }

    /** @return the request object, in the protocol's field order */
    private Map<String, Object> request(String func, List<Object> args) {
        Map<String, Object> req = new LinkedHashMap<>();
        req.put("func", func);
        req.put("args", args);
        req.put("uuid", uuid);
        req.put("ver", PROTOCOL_VERSION);
        req.put("lang", LANGUAGE);
        req.put("argsL", args.size());
        return req;
    }

    private Map<String, Object> exchange(String call, Map<String, Object> request) {
        if (socket == null) {
            throw new CoppeliaException("the connection to CoppeliaSim at " + endpoint + " is closed (" + call + ")");
        }
        byte[] bytes;
        try {
            bytes = CBOR.writeValueAsBytes(request);
        } catch (IOException e) {
            throw new IllegalArgumentException("cannot encode the arguments of " + call + ": " + e.getMessage(), e);
        }
        if (!socket.send(bytes, 0)) {
            throw lost(call);
        }
        byte[] raw = socket.recv(0);
        if (raw == null) {
            throw lost(call);
        }
        roundTrips++;
        return decode(call, raw);
    }

    private Map<String, Object> decode(String call, byte[] raw) {
        Object decoded;
        try {
            decoded = CBOR.readValue(raw, Object.class);
        } catch (IOException e) {
            throw fail(call, "CoppeliaSim at " + endpoint + " answered " + call + " with a message that is not CBOR: "
                    + e.getMessage());
        }
        if (!(decoded instanceof Map<?, ?> m)) {
            throw fail(call, "CoppeliaSim at " + endpoint + " answered " + call + " with " + decoded
                    + ", not an object with 'ret', 'err' or 'func'");
        }
        Map<String, Object> reply = new LinkedHashMap<>();
        m.forEach((k, v) -> reply.put(String.valueOf(k), v));
        return reply;
    }

    private CoppeliaException lost(String call) {
        closeSocket();
        if (!answered) {
            return new CoppeliaException(noCoppeliaSim(endpoint));
        }
        return new CoppeliaException.Lost("CoppeliaSim at " + endpoint + " did not answer " + call + " within "
                + timeouts.call().toSeconds() + " s; the connection is lost (is CoppeliaSim still running?)");
    }

    /** @return the line that says nothing answers at {@code endpoint} */
    static String noCoppeliaSim(String endpoint) {
        return "no CoppeliaSim at " + endpoint + (endpoint.equals(DEFAULT_ENDPOINT)
                ? " (start CoppeliaSim 4.6+; its ZMQ remote API listens there by default)"
                : " (start CoppeliaSim 4.6+ with its ZMQ remote API listening there; its default is "
                        + DEFAULT_ENDPOINT + ")");
    }

    private CoppeliaException fail(String call, String message) {
        closeSocket();
        return new CoppeliaException(message);
    }

    private void closeSocket() {
        if (socket != null) {
            context().destroySocket(socket);
            socket = null;
        }
    }

    @Override
    public void close() {
        if (socket != null && answered) {
            try {
                socket.setReceiveTimeOut(millis(Math.min(1000, timeouts.call().toMillis())));
                exchange(END, request(END, List.of()));
            } catch (CoppeliaException e) {
                // leaving anyway: the server forgets a silent client after its own timeout
            }
        }
        closeSocket();
    }
}
