package org.collisionsim.gui;

import static org.assertj.core.api.Assumptions.assumeThat;

import java.awt.GraphicsEnvironment;
import java.nio.file.Path;
import java.time.Duration;
import java.util.Map;
import java.util.UUID;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.Executors;
import java.util.function.BooleanSupplier;
import java.util.prefs.BackingStoreException;
import java.util.prefs.Preferences;
import org.assertj.swing.core.BasicRobot;
import org.assertj.swing.core.Robot;
import org.assertj.swing.edt.GuiActionRunner;
import org.assertj.swing.fixture.DialogFixture;
import org.assertj.swing.fixture.JButtonFixture;
import org.assertj.swing.fixture.JLabelFixture;
import org.assertj.swing.timing.Timeout;

/**
 * What every desktop test needs: a display (the tests skip without one, so `mvnw verify` passes headless; CI runs
 * them under Xvfb), a robot, a desktop context of its own (scratch preferences, tile cache, results folder).
 */
final class GuiHarness implements AutoCloseable {

    /** One robot at a time drives the screen; flights share the machine with the other flight tests. */
    static final String SCREEN = "collisionsim-screen";
    static final String ONE_FLIGHT_AT_A_TIME = "collisionsim-emulated-flights";

    final Preferences prefs = Preferences.userRoot().node("/org/collisionsim/test-" + UUID.randomUUID());
    final ExecutorService io = Executors.newSingleThreadExecutor();
    final CountDownLatch exited = new CountDownLatch(1);
    final DesktopContext context;
    private Robot robot;

    GuiHarness(Path temp) {
        // the Broker on any free port, so runs share the machine; the collision check often enough to catch two
        // head-on drones (closing at 20 m/s) inside 5 m
        prefs.put("protocol.collision.checkPeriodMs", "100");
        context = new DesktopContext(prefs, Path.of("config"), temp.resolve("tiles"), temp.resolve("results"),
                Map.of(), io, exited::countDown);
    }

    static void assumeDisplay() {
        assumeThat(GraphicsEnvironment.isHeadless()).as("a display (DISPLAY, e.g. Xvfb)").isFalse();
    }

    Robot robot() {
        if (robot == null) {
            Desktop.installLook();
            robot = BasicRobot.robotWithCurrentAwtHierarchy();
        }
        return robot;
    }

    static void await(String what, Duration timeout, BooleanSupplier condition) throws InterruptedException {
        long deadline = System.nanoTime() + timeout.toNanos();
        while (!condition.getAsBoolean()) {
            if (System.nanoTime() > deadline) {
                throw new AssertionError("timed out waiting for " + what);
            }
            Thread.sleep(25);
        }
    }

    /** Waits until the label shows exactly this text (a check's message comes from a worker). */
    static void awaitText(JLabelFixture label, String text) throws InterruptedException {
        await("'" + text + "'", Duration.ofSeconds(20), () -> text.equals(label.text()));
    }

    /**
     * Clicks a dialog's button that closes it and waits until it has closed. Under a loaded Xvfb a robot click now
     * and then never reaches the button (CI saw the protocol dialog stay open after its OK was clicked), so the
     * click is repeated while the dialog is still open with the button enabled.
     */
    static void closeWith(DialogFixture dialog, String button) throws InterruptedException {
        JButtonFixture b = dialog.button(button);
        // generous: beside two CPU hogs the JVM gets a third of a core, and the dialog's check takes its time
        b.requireEnabled(Timeout.timeout(60, TimeUnit.SECONDS));
        long deadline = System.nanoTime() + Duration.ofSeconds(90).toNanos();
        while (GuiActionRunner.execute(() -> dialog.target().isShowing())) {
            if (System.nanoTime() > deadline) {
                throw new AssertionError("dialog '" + dialog.target().getName() + "' stayed open after " + button
                        + " (it says: " + GuiActionRunner.execute(() -> said(dialog.target())) + ")");
            }
            if (GuiActionRunner.execute(() -> b.target().isShowing() && b.target().isEnabled())) {
                b.click();
            }
            pollFor(Duration.ofSeconds(3), () -> !GuiActionRunner.execute(() -> dialog.target().isShowing()));
        }
    }

    /** The texts of a window's labels: why a dialog refused to close. */
    private static String said(java.awt.Container c) {
        StringBuilder sb = new StringBuilder();
        for (java.awt.Component child : c.getComponents()) {
            if (child instanceof javax.swing.JLabel l && l.getText() != null && !l.getText().isBlank()) {
                sb.append('[').append(l.getText()).append(']');
            } else if (child instanceof java.awt.Container inner) {
                sb.append(said(inner));
            }
        }
        return sb.toString();
    }

    /** Waits until the condition holds or the timeout passes, whichever comes first. */
    static void pollFor(Duration timeout, BooleanSupplier condition) throws InterruptedException {
        long deadline = System.nanoTime() + timeout.toNanos();
        while (!condition.getAsBoolean() && System.nanoTime() < deadline) {
            Thread.sleep(25);
        }
    }

    @Override
    public void close() throws BackingStoreException {
        if (robot != null) {
            robot.cleanUp();
        }
        io.shutdown();
        prefs.removeNode();
    }
}
