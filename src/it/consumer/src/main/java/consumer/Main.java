package consumer;

import io.github.conaim.app.report.ReproductionReport;
import io.github.conaim.app.report.TrajectoryRenderer;
import io.github.conaim.attention.pioneer.AttentionParameters;
import io.github.conaim.attention.pioneer.AttentionPathway;
import io.github.conaim.core.Mind;
import io.github.conaim.sim.SimOutsideCommunication;
import io.github.conaim.sim.scene.SceneLoader;
import java.nio.file.Path;
import java.util.List;

/**
 * A library user's first program: the attention pathway on the simulated Pioneer; then a report,
 * which needs the optional XChart this project does not depend on, and says so; and the CoppeliaSim
 * body, which needs the optional JeroMQ and Jackson CBOR, and says so.
 */
public final class Main {

    private Main() {
    }

    public static void main(String[] args) {
        SimOutsideCommunication body = SimOutsideCommunication.of(new SceneLoader().loadStandard("validation"));
        Mind mind = Mind.stepped(Mind.DEFAULT_CYCLE_PERIOD_MS);
        AttentionPathway attention = AttentionPathway.install(mind, body, AttentionParameters.DEFAULTS);
        for (int i = 0; i < 50; i++) {
            mind.step();   // the mind senses the last readings, perceives, attends and acts
            body.step();   // then the world advances one cycle
        }
        int winner = attention.winner();
        System.out.println("consumer: winner " + winner + " after 50 cycles, t = " + mind.getClock().millis() + " ms");
        if (winner < 0 || winner > 7) {
            System.exit(1);
        }
        try {
            ReproductionReport.write(List.of(), Path.of("report.md"), TrajectoryRenderer.discover());
            System.out.println("consumer: a report was written without XChart");
            System.exit(1);
        } catch (IllegalStateException e) {
            System.out.println("consumer: report: " + e.getMessage());
        }
        try {
            io.github.conaim.coppelia.RemoteApi.connect(io.github.conaim.coppelia.RemoteApi.DEFAULT_ENDPOINT,
                    io.github.conaim.coppelia.RemoteApi.Timeouts.DEFAULT).close();
            System.out.println("consumer: connected to CoppeliaSim without JeroMQ");
            System.exit(1);
        } catch (IllegalStateException e) {
            System.out.println("consumer: coppelia: " + e.getMessage());
        }
    }
}
