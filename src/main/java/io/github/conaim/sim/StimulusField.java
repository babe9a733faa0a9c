package io.github.conaim.sim;

import io.github.conaim.robot.BumperReading;
import io.github.conaim.robot.Pose;
import io.github.conaim.sim.scene.MovingObject;
import io.github.conaim.sim.scene.Schedule;
import io.github.conaim.sim.scene.SoundSource;
import io.github.conaim.sim.scene.Stimuli;
import io.github.conaim.sim.scene.TouchSource;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.List;
import java.util.SplittableRandom;
import org.dyn4j.dynamics.Body;
import org.dyn4j.dynamics.BodyFixture;
import org.dyn4j.dynamics.contact.ContactConstraint;
import org.dyn4j.dynamics.contact.SolvedContact;
import org.dyn4j.geometry.Geometry;
import org.dyn4j.geometry.MassType;
import org.dyn4j.geometry.Vector2;
import org.dyn4j.world.World;

/**
 * The attentive robot's touch and hearing, and the scene's stimulus bodies, for
 * {@link PioneerWorld}:
 * <ul>
 *   <li><b>Bumper.</b> After every physics step, every contact point dyn4j reports between the
 *       attentive robot's body and another body is counted on the {@link BumperRing} segment that
 *       covers its bearing; the segment is "in contact" for the cycle and its last contact time is
 *       the end of that step.</li>
 *   <li><b>Moving objects</b> are kinematic discs (infinite mass): before every physics step each
 *       is put at its path's closed-form position for the step's start time with the path's
 *       velocity, and after the cycle at the exact position for the cycle's end, so its trajectory
 *       never drifts and is the same whatever the robots do. Kinematic bodies are not stopped by
 *       walls (dyn4j resolves no contact between two infinite masses), and a robot they hit is
 *       pushed and collides.</li>
 *   <li><b>Touch sources</b> are kinematic discs with a <em>sensor</em> fixture (dyn4j detects their
 *       contacts and resolves none: a touch presses without pushing, and sonar and laser do not see
 *       the finger, so a touch near a sonar is not a sonar "collision"), moved by a small state machine:
 *       parked far away; at an onset placed outside the body along the occurrence's bearing and
 *       moved straight towards the body's centre; at the first reported contact the touch is logged
 *       and the disc withdraws along the same line at the same speed; at the occurrence's end it is
 *       parked again. Their contacts are touches, never collisions.</li>
 *   <li><b>Hearing</b> is computed at the end of every cycle by the {@link MicrophonePair} from the
 *       sound sources that are on at that time.</li>
 * </ul>
 * Scenes without stimuli add no bodies and draw no random numbers, so the thesis scenes run as before.
 */
final class StimulusField {

    /** Marks the dyn4j bodies of stimuli (user data), so sensing and the broad phase treat them as moving. */
    static final class StimulusBody {
        final String label;
        final boolean toucher;

        StimulusBody(String label, boolean toucher) {
            this.label = label;
            this.toucher = toucher;
        }
    }

    private enum Phase { IDLE, APPROACH, WITHDRAW }

    /** Runtime state of one touch source. */
    private static final class Toucher {
        final TouchSource spec;
        final Body body;
        final String label;
        Phase phase = Phase.IDLE;
        long occurrence = -1;
        double endMs;
        double phaseStartMs;
        double ox;
        double oy;
        double ex;
        double ey;
        double maxTravel;

        Toucher(TouchSource spec, Body body, String label) {
            this.spec = spec;
            this.body = body;
            this.label = label;
        }
    }

    private static final double PARK = 1.0e4;

    private final Stimuli stimuli;
    private final PioneerModel model;
    private final BumperRing ring;
    private final MicrophonePair mics;
    private final List<Body> moverBodies = new ArrayList<>();
    private final List<Toucher> touchers = new ArrayList<>();
    private final List<Body> bodies = new ArrayList<>();
    private final long[] lastSound;

    private final boolean[] inContact;
    private final long[] lastContact;
    private double[] hearing = new double[2];
    private final List<StimulusEvent> events = new ArrayList<>();
    private SplittableRandom rng = new SplittableRandom(0);
    private long timeMs;

    StimulusField(Stimuli stimuli, PioneerModel model, BumperRing ring, MicrophonePair mics) {
        this.stimuli = stimuli;
        this.model = model;
        this.ring = ring;
        this.mics = mics;
        List<MovingObject> movers = stimuli.movers();
        for (int i = 0; i < movers.size(); i++) {
            MovingObject m = movers.get(i);
            String label = "mover $.movers[" + i + "]" + (m.name().isEmpty() ? "" : " \"" + m.name() + "\"");
            moverBodies.add(disc(m.radius(), new StimulusBody(label, false)));
        }
        List<TouchSource> ts = stimuli.touches();
        for (int i = 0; i < ts.size(); i++) {
            TouchSource t = ts.get(i);
            String label = "touch source $.touches[" + i + "]" + (t.name().isEmpty() ? "" : " \"" + t.name() + "\"");
            Body finger = disc(t.radius(), new StimulusBody(label, true));
            // a sensor fixture: dyn4j reports its contacts but resolves none, and range sensors do not see it
            finger.getFixture(0).setSensor(true);
            touchers.add(new Toucher(t, finger, label));
        }
        bodies.addAll(moverBodies);
        touchers.forEach(t -> bodies.add(t.body));
        lastSound = new long[stimuli.sounds().size()];
        inContact = new boolean[ring.segments()];
        lastContact = new long[ring.segments()];
    }

    private static Body disc(double radius, StimulusBody marker) {
        Body b = new Body();
        BodyFixture f = b.addFixture(Geometry.createCircle(radius));
        f.setFriction(Pioneer.BODY_FRICTION);
        f.setRestitution(0.0);
        b.setMass(MassType.INFINITE);
        b.setAtRestDetectionEnabled(false);
        b.setUserData(marker);
        return b;
    }

    /** @return the stimulus bodies, movers first, to add to each rebuilt world after the robots */
    List<Body> bodies() {
        return bodies;
    }

    /** @return true if the fixture belongs to a touch source (its contacts are not collisions) */
    static boolean isToucher(BodyFixture f, Body b) {
        return b != null && b.getUserData() instanceof StimulusBody s && s.toucher;
    }

    /** @return the label of a stimulus body, or null */
    static String label(Body b) {
        return b != null && b.getUserData() instanceof StimulusBody s ? s.label : null;
    }

    /** Back to time 0: movers at their start, touch sources parked, senses cleared. */
    void reset(World<Body> world) {
        timeMs = 0;
        rng = new SplittableRandom(0);
        Arrays.fill(inContact, false);
        Arrays.fill(lastContact, BumperReading.NEVER);
        Arrays.fill(lastSound, -1);
        events.clear();
        hearing = new double[2];
        for (int i = 0; i < moverBodies.size(); i++) {
            moveTo(world, moverBodies.get(i), stimuli.movers().get(i).path(), 0.0, true);
        }
        for (int i = 0; i < touchers.size(); i++) {
            Toucher t = touchers.get(i);
            t.phase = Phase.IDLE;
            t.occurrence = -1;
            park(world, t.body, i);
        }
    }

    /** @param touchRng draws the bearings of touch sources with {@code order = random} */
    void reseed(SplittableRandom touchRng) {
        rng = touchRng;
    }

    /** Starts a cycle: the in-contact flags are per cycle. */
    void beginCycle() {
        Arrays.fill(inContact, false);
    }

    /** Puts every stimulus body where it is at {@code startMs} with its velocity for the coming step. */
    void beforeSubStep(World<Body> world, double startMs, Pioneer robot) {
        double t = startMs / 1000.0;
        for (int i = 0; i < moverBodies.size(); i++) {
            moveTo(world, moverBodies.get(i), stimuli.movers().get(i).path(), t, false);
        }
        for (int i = 0; i < touchers.size(); i++) {
            Toucher k = touchers.get(i);
            Schedule s = k.spec.schedule();
            if (k.phase != Phase.IDLE && startMs >= k.endMs) {
                k.phase = Phase.IDLE;
                park(world, k.body, i);
            }
            if (k.phase == Phase.IDLE) {
                long occ = s.onsetIndexAtOrBefore((long) Math.floor(startMs));
                if (occ >= 0 && occ > k.occurrence && startMs < s.onset(occ) + s.durationMs()) {
                    begin(k, occ, robot, startMs);
                }
            }
            if (k.phase != Phase.IDLE) {
                placeToucher(world, k, startMs);
            }
        }
    }

    private void begin(Toucher k, long occ, Pioneer robot, double startMs) {
        List<Double> bs = k.spec.bearingsDeg();
        double bearingDeg = k.spec.random() ? bs.get(rng.nextInt(bs.size())) : bs.get((int) (occ % bs.size()));
        double beta = Math.toRadians(bearingDeg);
        Pose p = robot.pose();
        double hl = model.bodyLength() / 2;
        double hw = model.bodyWidth() / 2;
        double cb = Math.abs(Math.cos(beta));
        double sb = Math.abs(Math.sin(beta));
        // distance from the centre to the body's outline along the bearing
        double edge = Math.min(cb > 1e-12 ? hl / cb : Double.POSITIVE_INFINITY, sb > 1e-12 ? hw / sb
                : Double.POSITIVE_INFINITY);
        double d0 = edge + k.spec.startGap() + k.spec.radius();
        k.ex = Math.cos(p.yaw() + beta);
        k.ey = Math.sin(p.yaw() + beta);
        k.ox = p.x() + d0 * k.ex;
        k.oy = p.y() + d0 * k.ey;
        k.maxTravel = k.spec.startGap() + 2 * k.spec.radius();
        k.occurrence = occ;
        k.endMs = k.spec.schedule().onset(occ) + k.spec.schedule().durationMs();
        k.phaseStartMs = startMs;
        k.phase = Phase.APPROACH;
    }

    private void placeToucher(World<Body> world, Toucher k, double startMs) {
        double v = k.spec.speed();
        double travelled = Math.min(k.maxTravel, v * (startMs - k.phaseStartMs) / 1000.0);
        double sign = k.phase == Phase.APPROACH ? -1 : 1;
        double x = k.ox + sign * travelled * k.ex;
        double y = k.oy + sign * travelled * k.ey;
        double speed = travelled < k.maxTravel ? v : 0.0;
        Body b = k.body;
        b.getTransform().setTranslation(x, y);
        b.setLinearVelocity(sign * speed * k.ex, sign * speed * k.ey);
        b.setAngularVelocity(0.0);
        world.getBroadphaseDetector().update(b);
    }

    /**
     * Counts the attentive robot's contacts of the step that ended at {@code endMs} (exact, a
     * fraction when the sub-steps do not divide the cycle; contacts and events are stamped with
     * its whole milliseconds); touch sources withdraw from that exact time.
     */
    void afterSubStep(World<Body> world, double endMs, Pioneer robot) {
        long stamp = (long) Math.floor(endMs);
        Pose p = robot.pose();
        for (ContactConstraint<Body> c : world.getContacts(robot.body)) {
            Body other = c.getOtherBody(robot.body);
            boolean finger = other.getUserData() instanceof StimulusBody sb && sb.toucher;
            if (!c.isEnabled() || (c.isSensor() && !finger) || c.getContacts().isEmpty()) {
                continue;
            }
            double px = 0;
            double py = 0;
            int n = 0;
            for (SolvedContact sc : c.getContacts()) {
                Vector2 pt = sc.getPoint();
                int seg = ring.segmentOf(pt.x, pt.y, p.x(), p.y(), p.yaw());
                inContact[seg] = true;
                lastContact[seg] = stamp;
                px += pt.x;
                py += pt.y;
                n++;
            }
            for (Toucher k : touchers) {
                if (k.body == other && k.phase == Phase.APPROACH) {
                    events.add(new StimulusEvent(StimulusEvent.Kind.TOUCH, stamp, px / n, py / n, k.label));
                    Vector2 at = k.body.getTransform().getTranslation();
                    k.ox = at.x;
                    k.oy = at.y;
                    k.phaseStartMs = endMs;
                    k.phase = Phase.WITHDRAW;
                }
            }
        }
    }

    /** Ends a cycle at {@code now}: movers at their exact positions, then hearing and beep onsets. */
    void endCycle(World<Body> world, long now, Pioneer robot) {
        timeMs = now;
        for (int i = 0; i < moverBodies.size(); i++) {
            moveTo(world, moverBodies.get(i), stimuli.movers().get(i).path(), now / 1000.0, true);
        }
        List<SoundSource> sounds = stimuli.sounds();
        for (int i = 0; i < sounds.size(); i++) {
            SoundSource s = sounds.get(i);
            long occ = s.schedule().occurrenceAt(now);
            if (occ >= 0 && occ != lastSound[i]) {
                lastSound[i] = occ;
                events.add(new StimulusEvent(StimulusEvent.Kind.SOUND, s.schedule().onset(occ), s.x(), s.y(),
                        "sound source $.sounds[" + i + "]" + (s.name().isEmpty() ? "" : " \"" + s.name() + "\"")));
            }
        }
        hearing = sounds.isEmpty() ? new double[2] : mics.hear(robot.pose(), sounds, now);
    }

    private static void moveTo(World<Body> world, Body b, MovingObject.Path path, double t, boolean exact) {
        double[] pos = path.position(t);
        b.getTransform().setTranslation(pos[0], pos[1]);
        if (exact) {
            b.setLinearVelocity(0.0, 0.0);
        } else {
            double[] v = path.velocity(t);
            b.setLinearVelocity(v[0], v[1]);
        }
        if (world.containsBody(b)) {
            world.getBroadphaseDetector().update(b);
        }
    }

    private void park(World<Body> world, Body b, int i) {
        b.getTransform().setTranslation(PARK + 10.0 * i, -PARK);
        b.setLinearVelocity(0.0, 0.0);
        if (world.containsBody(b)) {
            world.getBroadphaseDetector().update(b);
        }
    }

    /** @return the bumper reading at the end of the last cycle */
    BumperReading bumper() {
        return new BumperReading(timeMs, inContact, lastContact);
    }

    /** @return {left, right} microphone intensities at the end of the last cycle */
    double[] hearing() {
        return hearing.clone();
    }

    /** @return the touches and beep onsets since the reset, in order */
    List<StimulusEvent> events() {
        return Collections.unmodifiableList(new ArrayList<>(events));
    }

    /** @return the current centre of every moving object, {x, y} each */
    List<double[]> moverPositions() {
        List<double[]> out = new ArrayList<>();
        for (Body b : moverBodies) {
            Vector2 t = b.getTransform().getTranslation();
            out.add(new double[] {t.x, t.y});
        }
        return out;
    }

    /** @return whether the scene has touch sources (which draw random bearings) */
    boolean drawsRandomNumbers() {
        return touchers.stream().anyMatch(t -> t.spec.random());
    }
}
