package io.github.conaim.sim.view;

import io.github.conaim.sim.BraitenbergController;
import io.github.conaim.sim.Pioneer;
import io.github.conaim.sim.PioneerWorld;
import io.github.conaim.sim.Overlay;
import io.github.conaim.sim.WorldRenderer;
import java.awt.event.KeyEvent;

/**
 * A Swing window that runs a {@link PioneerWorld} in real time (one cognitive cycle per
 * {@code cyclePeriodMs} of wall-clock time, scaled by a speed factor) and draws it with
 * {@link WorldRenderer}. For demos only: it reads the wall clock through Swing's timer, so it is
 * never part of a deterministic run, and no test needs it.
 *
 * <p>Keys: arrows drive the attentive robot (in {@link Drive#KEYS} mode), space stops it, B
 * toggles Braitenberg driving, R resets to a random start, P pauses, L and S toggle the laser and
 * sonar drawing, Escape closes.
 */
public final class LiveViewer {

    /** How the attentive robot is driven. */
    public enum Drive {
        /** Arrow keys. */
        KEYS,
        /** The Braitenberg controller on its own sonars. */
        BRAITENBERG,
        /** Not at all: wheels stopped. */
        STILL
    }

    private static final double KEY_STEP = 1.0;

    private final PioneerWorld world;
    private final WorldRenderer renderer;
    private final int periodMs;
    private final double[] wheels = new double[2];
    private Drive drive;
    private boolean paused;
    private boolean laser = true;
    private boolean sonar = true;
    private long resets;
    private final long seed;

    /**
     * @param world the world to run
     * @param drive how to drive the attentive robot
     * @param speed simulated seconds per wall-clock second (1 = real time)
     * @param width window content width, pixels
     * @param seed  seed of the random resets (R key)
     */
    public LiveViewer(PioneerWorld world, Drive drive, double speed, int width, long seed) {
        if (!(speed > 0)) {
            throw new IllegalArgumentException("speed must be positive, got " + speed);
        }
        this.world = world;
        this.drive = drive;
        this.renderer = new WorldRenderer(world.scene(), width);
        this.periodMs = (int) Math.max(1, Math.round(world.scene().world().cyclePeriodMs() / speed));
        this.seed = seed;
    }

    /**
     * Opens the window and blocks until it is closed.
     *
     * @throws InterruptedException if interrupted while waiting
     * @throws java.awt.HeadlessException if there is no display
     */
    public void showAndWait() throws InterruptedException {
        SimulationWindow.showAndWait("conaim view: " + world.scene().name(), renderer.width(), renderer.height(),
                periodMs, () -> {
                    if (!paused) {
                        tick();
                    }
                }, g -> renderer.paint(g, world, new Overlay(laser, sonar, -1, null, java.util.List.of(),
                        world.scene().name() + "  t = " + world.timeMs() / 1000.0 + " s  drive: " + drive
                                + (paused ? "  PAUSED" : "") + (world.isCollided() ? "  COLLIDED (R resets)" : ""))),
                this::key);
    }

    private void tick() {
        Pioneer a = world.attentive();
        if (drive == Drive.BRAITENBERG) {
            BraitenbergController.V_REP.wheels(a.sonar(), wheels);
            a.setWheels(wheels[0], wheels[1]);
        } else if (drive == Drive.STILL) {
            a.setWheels(0, 0);
        }
        world.step();
    }

    private void key(int code) {
        Pioneer a = world.attentive();
        switch (code) {
            case KeyEvent.VK_UP -> a.setWheels(a.leftWheel() + KEY_STEP, a.rightWheel() + KEY_STEP);
            case KeyEvent.VK_DOWN -> a.setWheels(a.leftWheel() - KEY_STEP, a.rightWheel() - KEY_STEP);
            case KeyEvent.VK_LEFT -> a.setWheels(a.leftWheel() - KEY_STEP / 2, a.rightWheel() + KEY_STEP / 2);
            case KeyEvent.VK_RIGHT -> a.setWheels(a.leftWheel() + KEY_STEP / 2, a.rightWheel() - KEY_STEP / 2);
            case KeyEvent.VK_SPACE -> a.setWheels(0, 0);
            case KeyEvent.VK_B -> drive = drive == Drive.BRAITENBERG ? Drive.KEYS : Drive.BRAITENBERG;
            case KeyEvent.VK_P -> paused = !paused;
            case KeyEvent.VK_L -> laser = !laser;
            case KeyEvent.VK_S -> sonar = !sonar;
            case KeyEvent.VK_R -> {
                resets++;
                if (world.scene().attentive().pose().isPresent()) {
                    world.reset(world.scene().attentive().pose().get(), seed + resets);
                } else {
                    world.resetRandom(seed + resets);
                }
            }
            default -> {
                // other keys do nothing
            }
        }
    }
}
