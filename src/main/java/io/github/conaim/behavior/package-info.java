/**
 * Behavioural codelets (thesis §7.4, Figs. 7.2–7.4; SPEC §6): each turns one learner
 * {@link io.github.conaim.learning.Action} into a {@link io.github.conaim.behavior.WheelCommand},
 * writing it every cycle into the {@link io.github.conaim.behavior.WheelsContainer} with
 * evaluation 1 when the learner chose it; the {@link io.github.conaim.behavior.WheelsCommandCodelet}
 * applies the container's MAX choice to the body's {@link io.github.conaim.robot.Motor}s.
 *
 * <p>Wiring in a stepped mind (memory names are the classes' constants; the winner's is the
 * attention pathway's, which this package does not know, so the wiring passes it in):
 * <pre>{@code
 * MemoryObject action = mind.createMemoryObject(LearnerCodelet.ACTION_MEMORY);
 * WheelsContainer wheels = WheelsContainer.create(mind);
 * RotateTowardsWinnerCodelet rotate = new RotateTowardsWinnerCodelet();
 * rotate.setWinnerMemoryName(winner.getName());
 * rotate.addInput(action); rotate.addInput(winner); rotate.addInput(groundTruth); rotate.addOutput(wheels);
 * learner.addEpisodeListener(rotate);
 * mind.insertCodelet(rotate, CyclePhase.BEHAVIOR);
 * WheelsCommandCodelet motor = new WheelsCommandCodelet(oc.getLeftWheel(), oc.getRightWheel());
 * motor.addInput(wheels);
 * mind.insertCodelet(motor, CyclePhase.MOTOR);
 * }</pre>
 */
package io.github.conaim.behavior;
