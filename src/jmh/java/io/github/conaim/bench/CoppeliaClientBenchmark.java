package io.github.conaim.bench;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.dataformat.cbor.databind.CBORMapper;
import io.github.conaim.coppelia.RemoteApi;
import java.time.Duration;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.TearDown;
import org.openjdk.jmh.annotations.Warmup;
import org.zeromq.SocketType;
import org.zeromq.ZContext;
import org.zeromq.ZMQ;

/**
 * The CoppeliaSim client's own cost per mind cycle: the three calls of a cycle whose wheels changed
 * ({@code conaim_drive}, {@code sim.step}, {@code conaim_sense}), each encoded in CBOR, sent over a
 * loopback REQ socket and its reply decoded, against a REP server in this process that answers at
 * once with replies of a real cycle's size (the sense reply: 8 sonars, 180 laser rays, a pose and a
 * time). What CoppeliaSim itself takes to step and sense is not in it.
 *
 * <p>Run: {@code mvn -q -Pbench -DskipTests package && java -jar target/benchmarks.jar CoppeliaClient -f 1 -wi 3 -i 5}
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MICROSECONDS)
@Warmup(iterations = 3, time = 2)
@Measurement(iterations = 5, time = 2)
public class CoppeliaClientBenchmark {

    private static final ObjectMapper CBOR = new CBORMapper();

    private ZContext context;
    private Thread server;
    private volatile boolean running;
    private RemoteApi api;
    private final List<Double> sonar = new ArrayList<>();
    private final List<Double> laser = new ArrayList<>();

    @Setup
    public void start() throws Exception {
        for (int i = 0; i < 8; i++) {
            sonar.add(0.5 + i * 0.01);
        }
        for (int i = 0; i < 180; i++) {
            laser.add(1.0 + i * 0.01);
        }
        context = new ZContext(1);
        String[] endpoint = new String[1];
        CountDownLatch bound = new CountDownLatch(1);
        running = true;
        server = new Thread(() -> serve(endpoint, bound), "bench-coppeliasim");
        server.setDaemon(true);
        server.start();
        bound.await();
        api = RemoteApi.connect(endpoint[0], new RemoteApi.Timeouts(Duration.ofSeconds(5), Duration.ofSeconds(5)));
    }

    private void serve(String[] endpoint, CountDownLatch bound) {
        ZMQ.Socket socket = context.createSocket(SocketType.REP);
        socket.setLinger(0);
        socket.setReceiveTimeOut(100);
        socket.bind("tcp://127.0.0.1:*");
        endpoint[0] = socket.getLastEndpoint();
        bound.countDown();
        byte[] empty;
        byte[] version;
        byte[] sense;
        try {
            empty = CBOR.writeValueAsBytes(Map.of("ret", List.of()));
            version = CBOR.writeValueAsBytes(Map.of("ret", List.of(40600)));
            Map<String, Object> s = new LinkedHashMap<>();
            s.put("ret", List.of(sonar, laser, List.of(0.1, 0.2, 0.3), 12.5));
            sense = CBOR.writeValueAsBytes(s);
            while (running) {
                byte[] raw = socket.recv(0);
                if (raw == null) {
                    continue;
                }
                Map<?, ?> req = CBOR.readValue(raw, Map.class);
                Object func = req.get("func");
                List<?> args = (List<?>) req.get("args");
                byte[] reply = "sim.getInt32Param".equals(func) ? version
                        : "sim.callScriptFunction".equals(func) && "conaim_sense".equals(args.get(0)) ? sense : empty;
                socket.send(reply, 0);
            }
        } catch (Exception e) {
            throw new IllegalStateException(e);
        } finally {
            context.destroySocket(socket);
        }
    }

    /** @return the readings of one cycle, after its drive and step */
    @Benchmark
    public List<Object> cycle() {
        api.call("sim.callScriptFunction", "conaim_drive", 17, 1.5, -1.5);
        api.call("sim.step");
        return api.call("sim.callScriptFunction", "conaim_sense", 17);
    }

    @TearDown
    public void stop() throws InterruptedException {
        api.close();
        running = false;
        server.join(2000);
        context.close();
    }
}
