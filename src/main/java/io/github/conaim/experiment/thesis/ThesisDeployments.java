package io.github.conaim.experiment.thesis;

import io.github.conaim.agent.LearningAgent;
import io.github.conaim.attention.ExponentialInhibitionOfReturn;
import io.github.conaim.attention.pioneer.AttentionParameters;
import io.github.conaim.core.Mind;
import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.ExperimentConfig;
import io.github.conaim.experiment.Experiment;
import io.github.conaim.experiment.validation.ValidationAgent;
import io.github.conaim.learning.StateMode;
import io.github.conaim.piaget.design.Deployment;
import io.github.conaim.piaget.design.DeploymentProvider;
import io.github.conaim.piaget.design.DesignRegistry;
import io.github.conaim.piaget.design.ThesisDesigns;
import io.github.conaim.sim.SimOutsideCommunication;
import io.github.conaim.sim.scene.SceneLoader;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.Supplier;

/**
 * Step 5 of the methodology for the thesis's designs: the real minds, which {@link #registry()}
 * puts into the declared designs. {@value ThesisDesigns#VALIDATION} deploys the {@link ValidationAgent}
 * in the {@code validation} scene; EXP01–EXP06 deploy the {@link LearningAgent} of their
 * experiment in their scene, with default parameters and the state mode of {@link #designMode}.
 *
 * <p><b>One mind per design.</b> An attentive experiment runs in three state modes whose minds
 * differ in one edge only: the state discretiser reads the salience map (SALIENCE), the sonars
 * (SONAR) or both (SALIENCE_SONAR). A design has one temporal course, so its deployment is the
 * SALIENCE_SONAR mind, the one with both inputs; the other two are that course minus one read
 * (checked by this package's tests).
 */
public final class ThesisDeployments implements DeploymentProvider {

    /** The provider of the thesis's deployments. */
    public ThesisDeployments() {
    }

    /**
     * @return every declared design (the thesis's and the Piagetian ones), the thesis's with their
     *         real minds
     */
    public static DesignRegistry registry() {
        return DesignRegistry.declared().withProviders(List.of(new ThesisDeployments()));
    }

    @Override
    public Map<String, Deployment> deployments() {
        Map<String, Deployment> out = new LinkedHashMap<>();
        out.put(ThesisDesigns.VALIDATION, named("io.github.conaim.experiment.validation.ValidationAgent in scene 'validation'",
                ThesisDeployments::validationMind));
        for (Experiment e : Experiment.thesis()) {
            StateMode mode = designMode(e);
            out.put(e.name(), named("io.github.conaim.agent.LearningAgent (" + e.name() + ", state mode " + mode
                    + ") in scene '" + e.scene() + "'", () -> learningMind(e, mode)));
        }
        return out;
    }

    /** @return the state mode whose mind a design's course declares: SALIENCE_SONAR when attentive, else SONAR */
    public static StateMode designMode(Experiment experiment) {
        return experiment.attentive() ? StateMode.SALIENCE_SONAR : StateMode.SONAR;
    }

    /** @return a new validation mind over a fresh world of the validation scene, SPEC defaults */
    public static Mind validationMind() {
        SimOutsideCommunication body = SimOutsideCommunication.of(new SceneLoader().loadStandard("validation"));
        AttentionParameters p = AttentionParameters.DEFAULTS;
        return new ValidationAgent(body, p, new ExponentialInhibitionOfReturn(p.ior())).mind();
    }

    /**
     * @param experiment the experiment
     * @param mode       one of its state modes
     * @return a new learning mind over a fresh world of the experiment's scene, default parameters
     */
    public static Mind learningMind(Experiment experiment, StateMode mode) {
        SimOutsideCommunication body = SimOutsideCommunication.of(experiment.loadScene());
        return LearningAgent.build(ExperimentConfig.defaults().agentSpec(new Configuration(experiment, mode)), body, 0L).mind();
    }

    private static Deployment named(String description, Supplier<Mind> build) {
        return new Deployment() {
            @Override
            public Mind build() {
                return build.get();
            }

            @Override
            public String description() {
                return description;
            }
        };
    }
}
