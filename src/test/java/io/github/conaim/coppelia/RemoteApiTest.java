package io.github.conaim.coppelia;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.net.ServerSocket;
import java.time.Duration;
import java.util.List;
import java.util.Map;
import java.util.UUID;
import org.junit.jupiter.api.Test;

/** The client's requests and replies against the protocol document (PROTOCOL.md of zmqRemoteApi), through the fake server. */
class RemoteApiTest {

    static final RemoteApi.Timeouts FAST = new RemoteApi.Timeouts(Duration.ofSeconds(5), Duration.ofSeconds(1));
    /** A connect timeout short enough for a test of nothing listening. */
    static final RemoteApi.Timeouts NOTHING = new RemoteApi.Timeouts(Duration.ofMillis(300), Duration.ofSeconds(1));

    @Test
    void aRequestHasTheProtocolsFieldsAndTypes() {
        try (FakeCoppeliaSim fake = new FakeCoppeliaSim(); RemoteApi api = RemoteApi.connect(fake.endpoint(), FAST)) {
            assertEquals(40600, api.version(), "connecting asks the version");
            List<Object> ret = api.call("sim.getInt32Param", 1);
            assertEquals(List.of(40600), ret);
            api.call("sim.setShapeColor", api.call("sim.createDummy", 0.01).get(0), null, 0, List.of(0.5, 0.25, 1.0));
            List<Map<String, Object>> reqs = fake.requests;
            assertEquals(4, reqs.size());
            assertEquals(reqs.get(0), reqs.get(1), "the probe is the version question");
            Map<String, Object> first = reqs.get(1);
            assertEquals(List.of("func", "args", "uuid", "ver", "lang", "argsL"), List.copyOf(first.keySet()));
            assertEquals("sim.getInt32Param", first.get("func"));
            assertEquals(List.of(1), first.get("args"));
            assertEquals(2, first.get("ver"));
            assertEquals("java", first.get("lang"));
            assertEquals(1, first.get("argsL"));
            String uuid = (String) first.get("uuid");
            assertEquals(uuid, UUID.fromString(uuid).toString(), "uuid is a UUID");
            Map<String, Object> color = reqs.get(3);
            assertEquals(uuid, color.get("uuid"), "one uuid per client");
            // argsL counts a null argument, which Lua would otherwise drop
            assertEquals(4, color.get("argsL"));
            List<?> args = (List<?>) color.get("args");
            assertEquals(null, args.get(1));
            assertEquals(List.of(0.5, 0.25, 1.0), args.get(3));
            assertEquals(4, api.roundTrips());
        }
    }

    @Test
    void aWaitIsAnsweredExecutedAndARepeatResendsTheRequest() {
        try (FakeCoppeliaSim fake = new FakeCoppeliaSim(); RemoteApi api = RemoteApi.connect(fake.endpoint(), FAST)) {
            fake.waitEvery = 1;
            fake.repeatOnce = "sim.startSimulation";
            api.call("sim.setStepping", true);
            api.call("sim.startSimulation");
            assertEquals(List.of(), api.call("sim.step"));
            assertEquals(1, fake.steps());
            List<String> funcs = fake.requests.stream().map(r -> (String) r.get("func")).toList();
            assertEquals(List.of("sim.getInt32Param", "sim.setStepping", "sim.startSimulation", "sim.startSimulation", "sim.step",
                    "_*executed*_"), funcs);
            Map<String, Object> executed = fake.requests.get(5);
            assertEquals(List.of(), executed.get("args"));
            assertEquals(0, executed.get("argsL"));
            assertEquals(fake.requests.get(2), fake.requests.get(3), "a repeat sends the same request");
            assertEquals(6, api.roundTrips(), "wait and repeat exchanges are round trips");
            assertEquals(List.of(), fake.faults);
        }
    }

    @Test
    void anErrorReplyNamesTheCallAndCoppeliaSimsMessage() {
        try (FakeCoppeliaSim fake = new FakeCoppeliaSim(); RemoteApi api = RemoteApi.connect(fake.endpoint(), FAST)) {
            CoppeliaException.Refused e = assertThrows(CoppeliaException.Refused.class,
                    () -> api.call("sim.getObject", "/Nothing"));
            assertEquals("sim.getObject", e.call());
            assertEquals("object does not exist (in function 'sim.getObject')", e.remoteMessage());
            assertEquals("CoppeliaSim refused sim.getObject: object does not exist (in function 'sim.getObject')",
                    e.getMessage());
            assertEquals(List.of(40600), api.call("sim.getInt32Param", 1), "the connection still works after an error");
        }
    }

    @Test
    void withNothingListeningTheFirstCallFailsInOneLineWithinTheConnectTimeout() throws Exception {
        int port;
        try (ServerSocket s = new ServerSocket(0)) {
            port = s.getLocalPort(); // free once closed: nothing listens there
        }
        String endpoint = "tcp://127.0.0.1:" + port;
        CoppeliaException e = assertThrows(CoppeliaException.class, () -> RemoteApi.connect(endpoint, NOTHING));
        assertEquals("no CoppeliaSim at " + endpoint + " (start CoppeliaSim 4.6+ with its ZMQ remote API listening"
                + " there; its default is tcp://localhost:23000)", e.getMessage());
        assertEquals("no CoppeliaSim at tcp://localhost:23000 (start CoppeliaSim 4.6+; its ZMQ remote API listens"
                + " there by default)", ZmqRemoteApi.noCoppeliaSim(RemoteApi.DEFAULT_ENDPOINT));
    }

    @Test
    void aServerThatStopsAnsweringIsALostConnection() {
        try (FakeCoppeliaSim fake = new FakeCoppeliaSim(); RemoteApi api = RemoteApi.connect(fake.endpoint(), FAST)) {
            fake.dieAtStep = 1;
            CoppeliaException e = assertThrows(CoppeliaException.class, () -> api.call("sim.step"));
            assertEquals("CoppeliaSim at " + fake.endpoint() + " did not answer sim.step within 1 s; the connection is"
                    + " lost (is CoppeliaSim still running?)", e.getMessage());
        }
    }

    @Test
    void endpointsAreTcpHostPort() {
        assertEquals("tcp://localhost:23000", RemoteApi.requireEndpoint("tcp://localhost:23000"));
        assertEquals("tcp://[::1]:23000", RemoteApi.requireEndpoint("tcp://[::1]:23000"));
        for (String bad : new String[] {"localhost:23000", "tcp://localhost", "tcp://h:0", "tcp://h:70000", "ipc://x"}) {
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> RemoteApi.requireEndpoint(bad));
            assertTrue(e.getMessage().endsWith("got '" + bad + "'"), e.getMessage());
        }
        assertInstanceOf(CoppeliaException.class, new CoppeliaException.Refused("f", "m"));
    }
}
