package io.github.conaim.agent;

import java.util.List;
import java.util.Objects;
import java.util.SplittableRandom;
import java.util.function.UnaryOperator;

/**
 * A wrapper that changes the observations, Gymnasium's {@code ObservationWrapper}: every
 * observation of a reset or a step goes through a function, and the wrapper declares the space of
 * what comes out. The declaration is checked when the wrapper is built: the function applied to
 * {@value #CHECKS} observations drawn from the wrapped space must lie in the declared space, or the
 * constructor refuses, naming what does not fit. (A sampled observation may differ from any the
 * environment gives; a function that needs real ones should declare a space wide enough.)
 *
 * <pre>{@code
 * Env flat = ObservationWrapper.flatten(env);   // one field "observation": the flat box
 * }</pre>
 */
public class ObservationWrapper extends EnvWrapper {

    /** How many sampled observations the declared space is checked against. */
    public static final int CHECKS = 8;

    private final ObservationSpace space;
    private final UnaryOperator<Environment.Observation> f;

    /**
     * @param env   the environment to wrap
     * @param space the space of the function's observations
     * @param f     what an observation becomes
     * @throws IllegalArgumentException if the function takes a sample of the wrapped space outside
     *                                  {@code space}
     */
    public ObservationWrapper(Env env, ObservationSpace space, UnaryOperator<Environment.Observation> f) {
        super(env);
        this.space = Objects.requireNonNull(space, "space");
        this.f = Objects.requireNonNull(f, "f");
        SplittableRandom r = new SplittableRandom(0);
        for (int k = 0; k < CHECKS; k++) {
            Environment.Observation in = env.observationSpace().sample(r);
            Environment.Observation out = f.apply(in);
            List<String> bad = out == null ? List.of("the function returned null") : space.violations(out);
            if (!bad.isEmpty()) {
                throw new IllegalArgumentException("the wrapper's declared observation space does not hold what it"
                        + " makes of the wrapped space's observations: " + String.join("; ", bad));
            }
        }
    }

    /**
     * Gymnasium's {@code FlattenObservation}: one field, {@code observation}, the wrapped space's
     * {@link ObservationSpace#flat() flat box}.
     *
     * @param env the environment to wrap
     * @return the wrapper
     */
    public static ObservationWrapper flatten(Env env) {
        ObservationSpace inner = env.observationSpace();
        Space.FlatBox flat = inner.flat();
        Space.FlatBox named = new Space.FlatBox("observation", flat.low(), flat.high(), flat.labels(), flat.whole(),
                flat.meaning());
        return new ObservationWrapper(env, new ObservationSpace(List.of(named)),
                o -> Environment.Observation.of(java.util.Map.of("observation", inner.flatten(o))));
    }

    /** @return what the function makes of {@code o} */
    public Environment.Observation observation(Environment.Observation o) {
        return f.apply(o);
    }

    @Override
    public ObservationSpace observationSpace() {
        return space;
    }

    @Override
    public Environment.Reset reset(long seed) {
        Environment.Reset r = env.reset(seed);
        return new Environment.Reset(f.apply(r.observation()), r.info());
    }

    @Override
    public Environment.Reset reset() {
        Environment.Reset r = env.reset();
        return new Environment.Reset(f.apply(r.observation()), r.info());
    }

    @Override
    public Environment.StepResult step(int action) {
        Environment.StepResult r = env.step(action);
        return new Environment.StepResult(f.apply(r.observation()), r.reward(), r.terminated(), r.truncated(),
                r.info());
    }
}
