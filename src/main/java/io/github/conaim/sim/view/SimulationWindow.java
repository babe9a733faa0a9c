package io.github.conaim.sim.view;

import java.awt.Dimension;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.event.KeyAdapter;
import java.awt.event.KeyEvent;
import java.awt.event.WindowAdapter;
import java.awt.event.WindowEvent;
import java.util.concurrent.CountDownLatch;
import java.util.function.Consumer;
import java.util.function.IntConsumer;
import javax.swing.JFrame;
import javax.swing.JPanel;
import javax.swing.SwingUtilities;
import javax.swing.Timer;
import javax.swing.WindowConstants;

/**
 * The Swing window of the live views: a fixed-size panel repainted after every tick of a Swing
 * timer, keys passed to the caller, Escape closes. It reads the wall clock (Swing's timer), so it is
 * for demos only and never part of a deterministic run.
 */
public final class SimulationWindow {

    private SimulationWindow() {
    }

    /**
     * Opens the window and blocks until it is closed.
     *
     * @param title    the window title
     * @param width    content width, pixels
     * @param height   content height, pixels
     * @param periodMs wall-clock milliseconds between ticks
     * @param tick     advances the simulation; runs on the Swing thread
     * @param paint    draws the current state
     * @param key      handles a key code other than Escape
     * @throws InterruptedException       if interrupted while waiting
     * @throws java.awt.HeadlessException if there is no display
     */
    public static void showAndWait(String title, int width, int height, int periodMs, Runnable tick,
            Consumer<Graphics2D> paint, IntConsumer key) throws InterruptedException {
        CountDownLatch closed = new CountDownLatch(1);
        SwingUtilities.invokeLater(() -> open(title, width, height, periodMs, tick, paint, key, closed));
        closed.await();
    }

    private static void open(String title, int width, int height, int periodMs, Runnable tick,
            Consumer<Graphics2D> paint, IntConsumer key, CountDownLatch closed) {
        JFrame frame = new JFrame(title);
        JPanel panel = new JPanel() {
            private static final long serialVersionUID = 1L;

            @Override
            protected void paintComponent(Graphics g) {
                super.paintComponent(g);
                paint.accept((Graphics2D) g);
            }
        };
        panel.setPreferredSize(new Dimension(width, height));
        frame.setDefaultCloseOperation(WindowConstants.DISPOSE_ON_CLOSE);
        frame.add(panel);
        frame.pack();
        frame.setResizable(false);
        Timer timer = new Timer(Math.max(1, periodMs), e -> {
            tick.run();
            panel.repaint();
        });
        frame.addKeyListener(new KeyAdapter() {
            @Override
            public void keyPressed(KeyEvent e) {
                if (e.getKeyCode() == KeyEvent.VK_ESCAPE) {
                    frame.dispose();
                } else {
                    key.accept(e.getKeyCode());
                }
            }
        });
        frame.addWindowListener(new WindowAdapter() {
            @Override
            public void windowClosed(WindowEvent e) {
                timer.stop();
                closed.countDown();
            }
        });
        frame.setLocationByPlatform(true);
        frame.setVisible(true);
        timer.start();
    }
}
