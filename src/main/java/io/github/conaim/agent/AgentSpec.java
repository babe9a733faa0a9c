package io.github.conaim.agent;

import io.github.conaim.attention.pioneer.AttentionParameters;
import io.github.conaim.behavior.HeadingController;
import io.github.conaim.behavior.TargetLatch;
import io.github.conaim.behavior.WheelCommand;
import io.github.conaim.core.Mind;
import io.github.conaim.learning.Action;
import io.github.conaim.learning.ActionRewards;
import io.github.conaim.learning.ActionSet;
import io.github.conaim.learning.CstOptions;
import io.github.conaim.learning.EpsilonSchedule;
import io.github.conaim.learning.LearnerSemantics;
import io.github.conaim.learning.LinearEpsilonSchedule;
import io.github.conaim.learning.StandardOptions;
import io.github.conaim.learning.StateDiscretiser;
import io.github.conaim.learning.StateEncoder;
import io.github.conaim.learning.StateMode;
import java.util.ArrayList;
import java.util.Collections;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Set;

/**
 * Everything that makes one learning agent of thesis Fig. 7.2, as an immutable value: whether it
 * attends, the state it learns over, its actions and their wheel speeds, the rotate controller,
 * the rewards and the learner. {@link LearningAgent#build} turns it into a mind. The cycle period is
 * not the spec's: the mind steps the period of the body it is built on
 * ({@link io.github.conaim.robot.SimulatedBody#cyclePeriodMs()}, {@link #DEFAULT_CYCLE_PERIOD_MS} for a
 * body that does not fix one).
 *
 * <p>{@link #thesis(boolean, StateEncoder.Factory, ActionSet)} gives the SPEC §6 values; the {@code with…}
 * methods return modified copies. Every component validates itself, so an {@code AgentSpec} that
 * exists is one that can be built.
 *
 * @param attentive     whether the CONAIM bottom-up pathway runs (EXP02/03/05/06) or not (EXP01/04)
 * @param encoder       what the learner's state is made of: a built-in {@link StateMode} (the
 *                      thesis's eq. 7.1, or an attentional encoder beyond it) or one's own
 * @param actions       the actions, in Q-table order
 * @param learner       the Q-learner's parameters and its exploration ε ({@link Exploration})
 * @param rewards       the reward of each executed action
 * @param wheels        the wheel speeds of the fixed-wheel actions
 * @param rotation      the rotate behaviours' controller and latch
 * @param attention     the attention pathway's parameters (used when {@code attentive})
 * @param senses        the senses, installed in this order: always sonar (the learner's state reads
 *                      it), and laser when {@code attentive}; names unique
 *                      ({@link Sense#defaults(boolean)}: the thesis's)
 * @param behaviours    the behaviour of each action that is not one of the thesis's six, or that
 *                      replaces a built-in one, by action name (a copy; none for the thesis's agents)
 */
public record AgentSpec(boolean attentive, StateEncoder.Factory encoder, ActionSet actions, Learner learner,
        Rewards rewards, Wheels wheels, Rotation rotation, AttentionParameters attention, List<Sense> senses,
        Map<String, BehaviourFactory> behaviours) {

    /**
     * SPEC §1: one cognitive cycle is 100 ms of simulated time ({@link Mind#DEFAULT_CYCLE_PERIOD_MS}):
     * the period of a mind built on a body that does not fix its own.
     */
    public static final int DEFAULT_CYCLE_PERIOD_MS = Mind.DEFAULT_CYCLE_PERIOD_MS;

    public AgentSpec {
        Objects.requireNonNull(encoder, "encoder");
        Objects.requireNonNull(actions, "actions");
        Objects.requireNonNull(learner, "learner");
        Objects.requireNonNull(rewards, "rewards");
        Objects.requireNonNull(wheels, "wheels");
        Objects.requireNonNull(rotation, "rotation");
        Objects.requireNonNull(attention, "attention");
        senses = List.copyOf(senses);
        Set<String> names = new HashSet<>();
        for (Sense sense : senses) {
            if (!names.add(sense.name())) {
                throw new IllegalArgumentException("the sense " + sense.name() + " is listed twice");
            }
        }
        if (!names.contains("sonar")) {
            throw new IllegalArgumentException("the senses " + names + " lack sonar, which the learner's state reads");
        }
        if (attentive && !names.contains("laser")) {
            throw new IllegalArgumentException("the senses " + names + " lack laser, which the attention pathway reads");
        }
        if (!attentive && encoder instanceof StateMode m && m.needsAttention()) {
            throw new IllegalArgumentException("a non-attentive agent has no salience map or winner: state mode " + m
                    + " needs attentive = true");
        }
        if (!attentive && actions.asList().stream().anyMatch(a -> a.needsWinner())) {
            throw new IllegalArgumentException("a non-attentive agent has no winner for the actions " + actions);
        }
        behaviours = Collections.unmodifiableMap(new LinkedHashMap<>(behaviours));
        for (String action : behaviours.keySet()) {
            if (actions.indexOf(action) < 0) {
                throw new IllegalArgumentException("a behaviour is given for " + action + ", which is not one of the"
                        + " actions " + actions);
            }
        }
    }

    /**
     * The agent with the thesis's behaviours, and one's own for none of its actions.
     */
    public AgentSpec(boolean attentive, StateEncoder.Factory encoder, ActionSet actions, Learner learner,
            Rewards rewards, Wheels wheels, Rotation rotation, AttentionParameters attention, List<Sense> senses) {
        this(attentive, encoder, actions, learner, rewards, wheels, rotation, attention, senses, Map.of());
    }

    /**
     * The agent with the thesis's senses ({@link Sense#defaults(boolean)}).
     */
    public AgentSpec(boolean attentive, StateEncoder.Factory encoder, ActionSet actions, Learner learner,
            Rewards rewards, Wheels wheels, Rotation rotation, AttentionParameters attention) {
        this(attentive, encoder, actions, learner, rewards, wheels, rotation, attention, Sense.defaults(attentive));
    }

    /**
     * @return the SPEC §6 agent with these senses, state and actions
     */
    public static AgentSpec thesis(boolean attentive, StateEncoder.Factory encoder, ActionSet actions) {
        return new AgentSpec(attentive, encoder, actions, Learner.THESIS, Rewards.THESIS, Wheels.THESIS,
                Rotation.THESIS, AttentionParameters.DEFAULTS);
    }

    /** @return a copy with another state encoder */
    public AgentSpec withEncoder(StateEncoder.Factory e) {
        return new AgentSpec(attentive, e, actions, learner, rewards, wheels, rotation, attention, senses, behaviours);
    }

    /** @return a copy with another learner */
    public AgentSpec withLearner(Learner l) {
        return new AgentSpec(attentive, encoder, actions, l, rewards, wheels, rotation, attention, senses, behaviours);
    }

    /** @return a copy with other rewards */
    public AgentSpec withRewards(Rewards r) {
        return new AgentSpec(attentive, encoder, actions, learner, r, wheels, rotation, attention, senses, behaviours);
    }

    /** @return a copy with other wheel speeds */
    public AgentSpec withWheels(Wheels w) {
        return new AgentSpec(attentive, encoder, actions, learner, rewards, w, rotation, attention, senses, behaviours);
    }

    /** @return a copy with another rotate controller or latch */
    public AgentSpec withRotation(Rotation r) {
        return new AgentSpec(attentive, encoder, actions, learner, rewards, wheels, r, attention, senses, behaviours);
    }

    /** @return a copy with other attention parameters */
    public AgentSpec withAttention(AttentionParameters a) {
        return new AgentSpec(attentive, encoder, actions, learner, rewards, wheels, rotation, a, senses, behaviours);
    }

    /**
     * @param list the senses, in installation order
     * @return a copy with these senses
     */
    public AgentSpec withSenses(List<Sense> list) {
        return new AgentSpec(attentive, encoder, actions, learner, rewards, wheels, rotation, attention, list,
                behaviours);
    }

    /**
     * @param action  one of the spec's actions
     * @param factory makes its behaviour codelet
     * @return a copy in which that action has this behaviour
     */
    public AgentSpec withBehaviour(Action action, BehaviourFactory factory) {
        Map<String, BehaviourFactory> all = new LinkedHashMap<>(behaviours);
        all.put(Objects.requireNonNull(action, "action").name(), Objects.requireNonNull(factory, "factory"));
        return new AgentSpec(attentive, encoder, actions, learner, rewards, wheels, rotation, attention, senses, all);
    }

    /**
     * @param all behaviours by action name
     * @return a copy with these behaviours in place of the spec's
     */
    public AgentSpec withBehaviours(Map<String, BehaviourFactory> all) {
        return new AgentSpec(attentive, encoder, actions, learner, rewards, wheels, rotation, attention, senses, all);
    }

    /**
     * @param more senses to install after the listed ones
     * @return a copy with these senses added
     */
    public AgentSpec withSenses(Sense... more) {
        List<Sense> all = new ArrayList<>(senses);
        all.addAll(List.of(more));
        return withSenses(all);
    }

    /**
     * The rewards of eq. 7.3 and §7.5 by kind of action ({@link ActionRewards}, the reward function
     * itself: the step that collides earns its collision reward instead), and {@code novelty},
     * beyond the thesis, added for each step that enters a cell not yet visited in the episode
     * ({@link NoveltyReward}); 0 leaves it out. {@code progress}, beyond the thesis too, is added for
     * each step that does not collide, per metre the body moved forward along its heading in it
     * ({@link ProgressReward}); 0 leaves it out.
     *
     * @param actions  eq. 7.3's four values
     * @param novelty  the novelty term per new cell
     * @param progress the progress term per metre moved forward
     */
    public record Rewards(ActionRewards actions, double novelty, double progress) {

        /** SPEC §6: forward 1, any turn or rotation 0.5, do nothing 0, collision 0, no novelty or progress term. */
        public static final Rewards THESIS = new Rewards(ActionRewards.thesis(), 0.0);

        /** @throws IllegalArgumentException if a term is not finite (eq. 7.3's values check themselves) */
        public Rewards {
            java.util.Objects.requireNonNull(actions, "actions");
            finite(novelty, "novelty reward");
            finite(progress, "progress reward");
        }

        /** Eq. 7.3's rewards and a novelty term, no progress term. */
        public Rewards(ActionRewards actions, double novelty) {
            this(actions, novelty, 0.0);
        }

        /** Eq. 7.3's rewards and a novelty term; each value is checked by {@link ActionRewards}. */
        public Rewards(double forward, double turn, double doNothing, double collision, double novelty) {
            this(new ActionRewards(forward, turn, doNothing, collision), novelty);
        }

        /** The rewards of eq. 7.3 without a novelty term. */
        public Rewards(double forward, double turn, double doNothing, double collision) {
            this(forward, turn, doNothing, collision, 0.0);
        }

        /** @return the reward of move forward */
        public double forward() {
            return actions.forward();
        }

        /** @return the reward of any turn or rotation */
        public double turn() {
            return actions.turn();
        }

        /** @return the reward of do nothing */
        public double doNothing() {
            return actions.doNothing();
        }

        /** @return the reward of the step that ends in a collision */
        public double collision() {
            return actions.collision();
        }

        /** @return a copy with another collision reward */
        public Rewards withCollision(double c) {
            return new Rewards(actions.collisionOf(c), novelty, progress);
        }

        /** @return a copy with another novelty term (beyond the thesis) */
        public Rewards withNovelty(double n) {
            return new Rewards(actions, n, progress);
        }

        /** @return a copy with another progress term, per metre moved forward (beyond the thesis) */
        public Rewards withProgress(double p) {
            return new Rewards(actions, novelty, p);
        }

        /** @return the reward of eq. 7.3 these values define, without the novelty and progress terms */
        public ActionRewards function() {
            return actions;
        }
    }

    /** Wheel speeds (left, right), rad/s, of the actions that drive fixed wheels. */
    public record Wheels(WheelCommand forward, WheelCommand turnLeft, WheelCommand turnRight) {

        /** SPEC §6 [resolution]: forward (4, 4), turn left (0, 2), turn right (2, 0). */
        public static final Wheels THESIS = new Wheels(new WheelCommand(4, 4), new WheelCommand(0, 2),
                new WheelCommand(2, 0));

        public Wheels {
            Objects.requireNonNull(forward, "forward");
            Objects.requireNonNull(turnLeft, "turnLeft");
            Objects.requireNonNull(turnRight, "turnRight");
        }

        /**
         * @param speed wheel speed, rad/s, positive
         * @return turns in place: left (−speed, +speed), right (+speed, −speed), forward kept
         */
        public Wheels withTurnsInPlace(double speed) {
            return new Wheels(forward, new WheelCommand(-speed, speed), new WheelCommand(speed, -speed));
        }
    }

    /**
     * The rotate behaviours' P controller limit and when they fix their target heading.
     *
     * @param maxAngularSpeed largest |ω| of the controller, rad/s (SPEC §6: 2)
     * @param latch           when the target heading is fixed
     */
    public record Rotation(double maxAngularSpeed, TargetLatch latch) {

        /** SPEC §6: |ω| ≤ 2 rad/s, target fixed when the action is selected. */
        public static final Rotation THESIS = new Rotation(HeadingController.DEFAULT_MAX_ANGULAR_SPEED,
                TargetLatch.ON_SELECTION);

        public Rotation {
            if (!(maxAngularSpeed > 0) || !Double.isFinite(maxAngularSpeed)) {
                throw new IllegalArgumentException("maxAngularSpeed must be positive and finite, got " + maxAngularSpeed);
            }
            Objects.requireNonNull(latch, "latch");
        }

        /** @return the controller: Kp, tolerance and the Pioneer's geometry of SPEC §6, this limit */
        public HeadingController controller() {
            return new HeadingController(HeadingController.DEFAULT_KP, maxAngularSpeed,
                    HeadingController.DEFAULT_TOLERANCE, HeadingController.DEFAULT_TRACK,
                    HeadingController.DEFAULT_WHEEL_RADIUS);
        }
    }

    /**
     * The Q-learner: which semantics, its parameters, the discretisation of eq. 7.1 and its
     * exploration.
     *
     * @param semantics       the textbook learner (SPEC §6) or CST 1.6's {@code QLearning}, which
     *                        the thesis used (§7.4)
     * @param cst             the CST learner's options (ignored by {@code STANDARD})
     * @param alpha           learning rate, in [0, 1]
     * @param gamma           discount, in [0, 1]
     * @param tau             levels per dimension τ, at least 2
     * @param lambda          level width λ, positive
     * @param salienceScaling how salience values become levels: eq. 7.1's min–max (the thesis), or
     *                        absolute levels (beyond the thesis: keeps distance information)
     * @param exploration     ε in training and in testing ({@link Exploration#THESIS}: SPEC §6's)
     * @param standard        the standard learner's options beyond the thesis: initial value,
     *                        exploration bonus, double Q ({@link StandardOptions#DEFAULTS}: none; the
     *                        CST learner takes only the defaults)
     */
    public record Learner(LearnerSemantics semantics, CstOptions cst, double alpha, double gamma, int tau,
            double lambda, StateDiscretiser.SalienceScaling salienceScaling, Exploration exploration,
            StandardOptions standard) {

        /**
         * SPEC §6: the standard learner, α = 0.5, γ = 0.9, τ = 5, λ = 0.2, min–max salience levels,
         * ε 0.95 → 0 in training and 0 in testing.
         */
        public static final Learner THESIS = new Learner(LearnerSemantics.STANDARD, CstOptions.DEFAULTS, 0.5, 0.9, 5,
                0.2, StateDiscretiser.SalienceScaling.MIN_MAX);

        public Learner {
            Objects.requireNonNull(semantics, "semantics");
            Objects.requireNonNull(cst, "cst");
            Objects.requireNonNull(salienceScaling, "salienceScaling");
            Objects.requireNonNull(exploration, "exploration");
            Objects.requireNonNull(standard, "standard");
            if (semantics == LearnerSemantics.CST && !standard.isDefault()) {
                throw new IllegalArgumentException("the CST learner has no initial value, exploration bonus or"
                        + " double Q (those are the standard learner's), got " + standard);
            }
            unit(alpha, "alpha");
            unit(gamma, "gamma");
            if (tau < 2) {
                throw new IllegalArgumentException("tau must be at least 2, got " + tau);
            }
            if (!(lambda > 0) || !Double.isFinite(lambda)) {
                throw new IllegalArgumentException("lambda must be positive and finite, got " + lambda);
            }
        }

        /** The learner with the thesis's standard-learner options ({@link StandardOptions#DEFAULTS}). */
        public Learner(LearnerSemantics semantics, CstOptions cst, double alpha, double gamma, int tau, double lambda,
                StateDiscretiser.SalienceScaling salienceScaling, Exploration exploration) {
            this(semantics, cst, alpha, gamma, tau, lambda, salienceScaling, exploration, StandardOptions.DEFAULTS);
        }

        /** The learner with SPEC §6's exploration ({@link Exploration#THESIS}). */
        public Learner(LearnerSemantics semantics, CstOptions cst, double alpha, double gamma, int tau, double lambda,
                StateDiscretiser.SalienceScaling salienceScaling) {
            this(semantics, cst, alpha, gamma, tau, lambda, salienceScaling, Exploration.THESIS);
        }

        /** @return a copy with other semantics and CST options */
        public Learner withSemantics(LearnerSemantics s, CstOptions options) {
            return new Learner(s, options, alpha, gamma, tau, lambda, salienceScaling, exploration, standard);
        }

        /** @return a copy with another exploration */
        public Learner withExploration(Exploration e) {
            return new Learner(semantics, cst, alpha, gamma, tau, lambda, salienceScaling, e, standard);
        }

        /** @return a copy with other standard-learner options (beyond the thesis) */
        public Learner withStandard(StandardOptions o) {
            return new Learner(semantics, cst, alpha, gamma, tau, lambda, salienceScaling, exploration, o);
        }
    }

    /**
     * The exploration ε, the probability of a random action, of the learner's training and test
     * episodes. Training episode k of N takes ε linearly from {@code epsilonStart} (k = 0) to
     * {@code epsilonEnd} (k = N − 1), both exact ({@link LinearEpsilonSchedule}); the value goes to
     * {@link io.github.conaim.learning.TabularLearner#setTrainingEpsilon}, which the CST learner maps
     * by {@link CstOptions#eMeaning()}. A test episode takes {@code testEpsilon}, a probability of a
     * random action under every learner and option. N is the run's: a built agent is told it by
     * {@link LearningAgent#exploreForTraining(int)}, and switched to testing by
     * {@link LearningAgent#exploreForTesting()}.
     *
     * @param epsilonStart ε at the first training episode, in [0, 1]
     * @param epsilonEnd   ε at the last training episode, in [0, 1]
     * @param testEpsilon  ε of every test episode, in [0, 1] (0: greedy)
     */
    public record Exploration(double epsilonStart, double epsilonEnd, double testEpsilon) {

        /**
         * SPEC §6 (thesis §7.5): 0.95 decaying linearly to 0 over the training episodes
         * ({@link LinearEpsilonSchedule#DEFAULT_START}, {@link LinearEpsilonSchedule#DEFAULT_END}),
         * greedy tests.
         */
        public static final Exploration THESIS = new Exploration(LinearEpsilonSchedule.DEFAULT_START,
                LinearEpsilonSchedule.DEFAULT_END, 0.0);

        /** @throws IllegalArgumentException naming the value outside [0, 1] (NaN included) */
        public Exploration {
            unit(epsilonStart, "epsilonStart");
            unit(epsilonEnd, "epsilonEnd");
            unit(testEpsilon, "testEpsilon");
        }

        /**
         * @param episodes the number of training episodes, positive
         * @return ε of training episode k, 0 ≤ k &lt; {@code episodes}
         */
        public EpsilonSchedule training(int episodes) {
            return new LinearEpsilonSchedule(epsilonStart, epsilonEnd, episodes);
        }

        /** @return ε of every test episode */
        public EpsilonSchedule test() {
            return EpsilonSchedule.constant(testEpsilon);
        }

        /** @return a copy with another test ε */
        public Exploration withTestEpsilon(double e) {
            return new Exploration(epsilonStart, epsilonEnd, e);
        }
    }

    private static void finite(double v, String what) {
        if (!Double.isFinite(v)) {
            throw new IllegalArgumentException(what + " must be finite, got " + v);
        }
    }

    private static void unit(double v, String what) {
        if (!(v >= 0 && v <= 1)) {
            throw new IllegalArgumentException(what + " must be in [0, 1], got " + v);
        }
    }
}
