package org.collisionsim.gui;

import static org.assertj.core.api.Assumptions.assumeThat;

import java.awt.GraphicsEnvironment;
import java.awt.Window;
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
import javax.swing.AbstractButton;
import javax.swing.JComboBox;
import javax.swing.JFileChooser;
import javax.swing.SwingUtilities;
import javax.swing.text.JTextComponent;
import org.assertj.swing.core.BasicRobot;
import org.assertj.swing.core.Robot;
import org.assertj.swing.edt.GuiActionRunner;
import org.assertj.swing.fixture.DialogFixture;
import org.assertj.swing.fixture.JButtonFixture;
import org.assertj.swing.fixture.JLabelFixture;
import org.assertj.swing.fixture.AbstractButtonFixture;
import org.assertj.swing.fixture.AbstractTwoStateButtonFixture;
import org.assertj.swing.fixture.AbstractWindowFixture;
import org.assertj.swing.fixture.JComboBoxFixture;
import org.assertj.swing.fixture.JFileChooserFixture;
import org.assertj.swing.fixture.JTextComponentFixture;
import org.assertj.swing.timing.Timeout;
import org.collisionsim.experiment.ProtocolCatalog;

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
                Map.of(), ProtocolCatalog.builtIn(), io, exited::countDown);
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
     * Types into a field as a user would, through the event thread: under a loaded Xvfb the keyboard focus reaches
     * a new window late, and robot keystrokes went elsewhere (CI: "focus owner: Null Component", a field left half
     * typed, a check's message never shown). Only a field a user could type into.
     */
    static void fill(JTextComponentFixture field, String text) {
        GuiActionRunner.execute(() -> {
            JTextComponent f = field.target();
            if (!f.isShowing() || !f.isEnabled() || !f.isEditable()) {
                throw new AssertionError("cannot type into '" + f.getName() + "': not showing, enabled and editable");
            }
            f.setText(text);
        });
    }

    /** Picks an item a drop-down offers, through the event thread as {@link #fill} types. */
    static void choose(JComboBoxFixture box, String item) {
        GuiActionRunner.execute(() -> {
            JComboBox<?> b = box.target();
            boolean offered = false;
            for (int i = 0; i < b.getItemCount(); i++) {
                offered |= item.equals(String.valueOf(b.getItemAt(i)));
            }
            if (!b.isShowing() || !b.isEnabled() || !offered) {
                throw new AssertionError("cannot pick '" + item + "' in '" + b.getName() + "'");
            }
            b.setSelectedItem(item);
        });
    }

    /**
     * Clicks a check box or radio button until it shows {@code selected}: under a loaded Xvfb a robot click now and
     * then never lands.
     */
    static void setSelected(AbstractTwoStateButtonFixture<?, ?> button, boolean selected) throws InterruptedException {
        AbstractButton b = button.target();
        clickUntil(button, "'" + b.getName() + "' to be " + (selected ? "selected" : "cleared"),
                () -> b.isSelected() == selected);
    }

    /**
     * Clicks a button until {@code effect} holds (read on the event thread). The robot clicks first, as a user would;
     * if the effect has not come 3 s later, the button is pressed through the event thread instead, and only while it
     * is still enabled and showing (so a click that landed is not repeated). Under a loaded Xvfb without a window
     * manager a robot click now and then misses: CI saw a modal dialog whose bounds Java had as (0, 0) drawn centred
     * on the screen, and 30 robot clicks on its OK land beside it.
     */
    static void clickUntil(AbstractButtonFixture<?, ?> button, String what, BooleanSupplier effect)
            throws InterruptedException {
        AbstractButton b = button.target();
        BooleanSupplier done = () -> GuiActionRunner.execute(effect::getAsBoolean);
        BooleanSupplier pressable = () -> GuiActionRunner.execute(() -> b.isShowing() && b.isEnabled());
        // generous: beside two CPU hogs the JVM gets a third of a core
        long deadline = System.nanoTime() + Duration.ofSeconds(90).toNanos();
        boolean robot = true;
        while (!done.getAsBoolean()) {
            if (System.nanoTime() > deadline) {
                throw new AssertionError("timed out waiting for " + what + " after clicking '" + b.getName()
                        + "' (windows: " + GuiActionRunner.execute(GuiHarness::windows) + "; screen: "
                        + screenshot() + ")");
            }
            if (pressable.getAsBoolean()) {
                if (robot) {
                    button.click();
                    robot = false;
                } else {
                    System.err.println("GuiHarness: a robot click on '" + b.getName() + "' had no effect in 3 s "
                            + "(windows: " + GuiActionRunner.execute(GuiHarness::windows) + "); pressing it on the"
                            + " event thread");
                    SwingUtilities.invokeLater(b::doClick);
                }
            }
            pollFor(Duration.ofSeconds(3), done);
        }
    }

    /** Clicks a window's button that opens a file chooser until one shows, and returns it. */
    static JFileChooserFixture openChooser(AbstractWindowFixture<?, ?, ?> window, String button)
            throws InterruptedException {
        clickUntil(window.button(button).requireEnabled(), "a file chooser", () -> {
            for (Window w : Window.getWindows()) {
                if (w.isShowing() && contains(w, JFileChooser.class)) {
                    return true;
                }
            }
            return false;
        });
        return window.fileChooser(Timeout.timeout(10, TimeUnit.SECONDS));
    }

    /** Clicks a file chooser's approve button until the chooser has closed. */
    static void approve(JFileChooserFixture chooser) throws InterruptedException {
        JFileChooser c = chooser.target();
        clickUntil(chooser.approveButton(), "the file chooser to close", () -> !c.isShowing());
    }

    private static boolean contains(java.awt.Container c, Class<?> type) {
        for (java.awt.Component child : c.getComponents()) {
            if (type.isInstance(child) || child instanceof java.awt.Container inner && contains(inner, type)) {
                return true;
            }
        }
        return false;
    }

    /** Waits until a configuration or protocol dialog's values, as the form holds them now, passed their check. */
    static void awaitChecked(DialogFixture dialog) throws InterruptedException {
        CheckedDialog<?, ?> d = (CheckedDialog<?, ?>) dialog.target();
        // generous: beside two CPU hogs the JVM gets a third of a core, and a check reads the scenario's files
        await("dialog '" + d.getName() + "' to check its values", Duration.ofSeconds(60),
                () -> GuiActionRunner.execute(() -> d.checkedNow() != null));
    }

    /** Clicks a window's button that closes it (its OK, Cancel, Close) and waits until it has closed. */
    static void closeWith(AbstractWindowFixture<?, ?, ?> window, String button) throws InterruptedException {
        JButtonFixture b = window.button(button);
        b.requireEnabled(Timeout.timeout(60, TimeUnit.SECONDS));
        Window w = window.target();
        clickUntil(b, "'" + w.getName() + "' to close (it says: " + GuiActionRunner.execute(() -> said(w)) + ")",
                () -> !w.isShowing());
    }

    /** Every window the JVM has: which one might have taken the click. */
    private static String windows() {
        StringBuilder sb = new StringBuilder();
        for (java.awt.Window w : java.awt.Window.getWindows()) {
            if (w.isShowing()) {
                sb.append('[').append(w.getClass().getSimpleName()).append(' ').append(w.getName()).append(' ')
                        .append(w.getBounds()).append(w.isFocused() ? " focused" : "")
                        .append(w instanceof java.awt.Dialog d && d.isModal() ? " modal" : "").append(']');
            }
        }
        return sb.toString();
    }

    /** The screen as it was when a dialog refused to close, for the failure report. */
    private static String screenshot() {
        try {
            Path file = Path.of("target", "gui-failures", "screen-" + System.currentTimeMillis() + ".png");
            java.nio.file.Files.createDirectories(file.getParent());
            java.awt.Rectangle all = new java.awt.Rectangle(java.awt.Toolkit.getDefaultToolkit().getScreenSize());
            javax.imageio.ImageIO.write(new java.awt.Robot().createScreenCapture(all), "png", file.toFile());
            return file.toString();
        } catch (java.io.IOException | java.awt.AWTException e) {
            return "none (" + e + ")";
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
