package org.collisionsim.gui;

import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.Dimension;
import java.awt.FlowLayout;
import java.awt.event.WindowAdapter;
import java.awt.event.WindowEvent;
import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JComboBox;
import javax.swing.JFrame;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JSlider;
import javax.swing.Timer;
import org.collisionsim.experiment.DroneSnapshot;
import org.collisionsim.experiment.FleetSnapshot;
import org.collisionsim.experiment.Phase;
import org.collisionsim.experiment.RunInfo;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.api.ProtocolView;
import org.collisionsim.report.CollisionRecord;
import org.collisionsim.report.DroneResult;
import org.collisionsim.report.ProtocolStates;
import org.collisionsim.report.ResultsReader;
import org.collisionsim.report.RunResult;
import org.collisionsim.report.Separations;
import org.collisionsim.report.TrackSample;

/**
 * Replays a results folder on the map of a live run: a time slider, play/pause and the speed. Each drone shows
 * where its track had it at that time, with its flown track so far, its mission's legs, and collision marks once
 * they happened. Drones are coloured by protocol state as the live map showed them when the folder has the
 * desktop's protocol-states.csv; a folder `run` wrote records each drone's flight mode only, and then the colour
 * says what the mode says: following its mission (AUTO), the protocol acting (any other mode in the air after the
 * test started: the stops and move-asides), landing, or before the test.
 */
final class ReplayWindow extends JFrame {

    static final String BEFORE = "before the test";
    static final String MISSION = "mission (AUTO)";
    static final String ACTING = "protocol acting";
    static final String LANDING = "landing (LAND)";
    static final Map<String, Color> LEGEND = legend();

    private static final int STEPS_PER_S = 10;
    private static final int FRAME_MS = 50;
    private static final String[] SPEEDS = {"1×", "2×", "5×", "10×", "20×", "50×"};

    private final ResultsReader.Folder folder;
    private final MapView map;
    private final JSlider slider;
    private final JButton play = new JButton("Play");
    private final JComboBox<String> speed = new JComboBox<>(SPEEDS);
    private final JLabel time = new JLabel(" ");
    private final Timer timer = new Timer(FRAME_MS, e -> advance());
    private final double startS;
    private final double endS;
    /** When the test started (the first AUTO report): collisions are timed from it. */
    private final double testStartS;
    /** Per drone, the index of its first AUTO sample (its size when it has none). */
    private final Map<Integer, Integer> firstAuto = new LinkedHashMap<>();
    /** Per drone, how many of its samples are drawn into its track so far. */
    private final Map<Integer, Integer> drawn = new LinkedHashMap<>();
    private double shownS = Double.NaN;

    ReplayWindow(ResultsReader.Folder folder, XyzTiles tiles, Runnable onClose) {
        super("CollisionSimulator — replay of " + folder.dir());
        setName("replay");
        this.folder = folder;
        RunResult r = folder.result();
        double first = Double.POSITIVE_INFINITY;
        double last = Double.NEGATIVE_INFINITY;
        double auto = Double.POSITIVE_INFINITY;
        for (DroneResult d : r.drones()) {
            int autoAt = d.track().size();
            for (int i = d.track().size() - 1; i >= 0; i--) {
                if ("AUTO".equals(d.track().get(i).mode())) {
                    autoAt = i;
                }
            }
            firstAuto.put(d.id(), autoAt);
            for (TrackSample t : d.track()) {
                first = Math.min(first, t.timeS());
                last = Math.max(last, t.timeS());
                if ("AUTO".equals(t.mode())) {
                    auto = Math.min(auto, t.timeS());
                }
            }
        }
        startS = Double.isFinite(first) ? first : 0;
        endS = Double.isFinite(last) ? last : 0;
        testStartS = Double.isFinite(auto) ? auto : startS;

        map = new MapView(tiles, 0);
        map.legend(folder.states().isEmpty() ? LEGEND : StateColours.LEGEND);
        map.show(info(folder));
        slider = new JSlider(0, (int) Math.round((endS - startS) * STEPS_PER_S), 0);
        slider.setName("replay.slider");
        slider.addChangeListener(e -> showAt(startS + slider.getValue() / (double) STEPS_PER_S));
        play.setName("replay.play");
        play.addActionListener(e -> playing(!timer.isRunning()));
        speed.setName("replay.speed");
        speed.setSelectedItem("10×");
        time.setName("replay.time");
        JButton fit = new JButton("Fit all");
        fit.setName("replay.fitAll");
        fit.addActionListener(e -> map.fitAll());

        JPanel controls = new JPanel(new BorderLayout(6, 0));
        controls.setBorder(BorderFactory.createEmptyBorder(4, 6, 4, 6));
        JPanel buttons = new JPanel(new FlowLayout(FlowLayout.LEFT, 4, 0));
        buttons.add(play);
        buttons.add(new JLabel("speed"));
        buttons.add(speed);
        buttons.add(fit);
        controls.add(buttons, BorderLayout.WEST);
        controls.add(slider, BorderLayout.CENTER);
        controls.add(time, BorderLayout.EAST);
        JLabel headline = new JLabel(String.format(Locale.ROOT, "%s: %s, protocol %s, %d drones, %d collision(s); "
                + "colours: %s", r.scenario(), r.outcome(), r.protocol(), r.drones().size(), r.collisions().size(),
                folder.states().isEmpty() ? "flight modes (the folder has no protocol states)" : "protocol states"));
        headline.setName("replay.headline");
        headline.setBorder(BorderFactory.createEmptyBorder(2, 6, 2, 6));
        add(controls, BorderLayout.NORTH);
        add(map, BorderLayout.CENTER);
        add(headline, BorderLayout.SOUTH);

        setDefaultCloseOperation(DISPOSE_ON_CLOSE);
        addWindowListener(new WindowAdapter() {
            @Override
            public void windowClosed(WindowEvent e) {
                timer.stop();
                map.tiles().dispose();
                onClose.run();
            }
        });
        setSize(new Dimension(1100, 800));
        setLocationByPlatform(true);
        showAt(startS);
    }

    /** The scenario as the map draws it: the missions of tracks.kml, or where each track starts. */
    private static RunInfo info(ResultsReader.Folder folder) {
        Map<Integer, List<GeoPoint>> missions = new LinkedHashMap<>();
        Map<Integer, Double> speeds = new LinkedHashMap<>();
        for (DroneResult d : folder.result().drones()) {
            List<GeoPoint> route = folder.missions().get(d.id());
            if (route == null && !d.track().isEmpty()) {
                route = List.of(point(d.track().get(0)));
            }
            if (route != null) {
                missions.put(d.id(), route);
            }
            speeds.put(d.id(), d.speedMps());
        }
        double collisionM;
        try {
            collisionM = Double.parseDouble(folder.result().configuration()
                    .getOrDefault("protocol.collision.distanceM", "5"));
        } catch (NumberFormatException e) {
            collisionM = 5; // the medium's default: only the safety circles' size depends on it
        }
        return new RunInfo(folder.result().scenario(), folder.result().backend(), folder.result().protocol(),
                missions, speeds, collisionM, folder.result().configuration());
    }

    void playing(boolean on) {
        if (on) {
            if (slider.getValue() >= slider.getMaximum()) {
                slider.setValue(0);
            }
            timer.start();
        } else {
            timer.stop();
        }
        play.setText(on ? "Pause" : "Play");
    }

    boolean isPlaying() {
        return timer.isRunning();
    }

    /** Simulated seconds shown now. */
    double shownS() {
        return shownS;
    }

    double endS() {
        return endS;
    }

    MapView map() {
        return map;
    }

    /** Shows the run at {@code t} seconds of its clock. */
    void seek(double t) {
        slider.setValue((int) Math.round((Math.max(startS, Math.min(endS, t)) - startS) * STEPS_PER_S));
    }

    private void advance() {
        String s = (String) speed.getSelectedItem();
        double factor = Double.parseDouble(s.substring(0, s.length() - 1));
        int next = slider.getValue() + (int) Math.max(1, Math.round(factor * FRAME_MS / 1000.0 * STEPS_PER_S));
        slider.setValue(Math.min(next, slider.getMaximum()));
        if (slider.getValue() >= slider.getMaximum()) {
            playing(false);
        }
    }

    private void showAt(double t) {
        if (!Double.isNaN(shownS) && t < shownS) {
            map.clearTracks();
            drawn.clear();
        }
        shownS = t;
        for (DroneResult d : folder.result().drones()) {
            int upTo = upTo(d.track(), t);
            int from = drawn.getOrDefault(d.id(), 0);
            if (upTo > from) {
                map.extendTrack(d.id(), d.track().subList(from, upTo).stream().map(ReplayWindow::point).toList());
                drawn.put(d.id(), upTo);
            }
        }
        List<CollisionRecord> happened = folder.result().collisions().stream()
                .filter(c -> testStartS + c.timeS() <= t).toList();
        // each collision marked where it happened, even when the slider jumps past it
        for (CollisionRecord c : happened) {
            map.show(snapshot(testStartS + c.timeS(), List.of(c)));
        }
        map.show(snapshot(t, happened));
        double testS = t - testStartS;
        map.caption(String.format(Locale.ROOT, "replay · %.1f s of %.1f s%s", t - startS, endS - startS,
                testS >= 0 ? String.format(Locale.ROOT, " · test %.1f s", testS) : " · before the test"));
        time.setText(String.format(Locale.ROOT, "%.1f / %.1f s", t - startS, endS - startS));
    }

    /** The fleet at {@code t} as the map takes it from a live run. */
    private FleetSnapshot snapshot(double t, List<CollisionRecord> collisions) {
        List<DroneSnapshot> drones = new ArrayList<>();
        for (DroneResult d : folder.result().drones()) {
            int upTo = upTo(d.track(), t);
            if (upTo == 0) {
                continue;
            }
            TrackSample now = d.track().get(upTo - 1);
            List<ProtocolStates.Change> changes = folder.states().get(d.id());
            String state = folder.states().isEmpty() ? state(now, upTo - 1 >= firstAuto.get(d.id()))
                    : stateAt(changes == null ? List.of() : changes, t);
            drones.add(new DroneSnapshot(d.id(), point(now), now.groundSpeedMps(), 0, now.headingDeg(), now.mode(),
                    false, 0, 0, 0, false, new ProtocolView(state, -1, List.of())));
        }
        double testS = t - testStartS;
        return new FleetSnapshot(t, testS >= 0 ? testS : Double.NaN, Phase.TEST_IN_PROGRESS, drones, collisions,
                Separations.NONE, null);
    }

    /** How many samples of {@code track} are at or before {@code t}. */
    private static int upTo(List<TrackSample> track, double t) {
        int lo = 0;
        int hi = track.size();
        while (lo < hi) {
            int mid = (lo + hi) >>> 1;
            if (track.get(mid).timeS() <= t) {
                lo = mid + 1;
            } else {
                hi = mid;
            }
        }
        return lo;
    }

    /** The protocol state of the last change at or before {@code t} ("" before the first). */
    private static String stateAt(List<ProtocolStates.Change> changes, double t) {
        String state = "";
        for (ProtocolStates.Change c : changes) {
            if (c.timeS() > t) {
                break;
            }
            state = c.state();
        }
        return state;
    }

    /** What a sample's mode says (see the class comment); {@code afterAuto}: the drone flew AUTO before. */
    static String state(TrackSample t, boolean afterAuto) {
        return switch (t.mode()) {
            case "LAND" -> LANDING;
            case "AUTO" -> MISSION;
            default -> afterAuto && t.relativeAltM() > 0.5 ? ACTING : BEFORE;
        };
    }

    private static GeoPoint point(TrackSample t) {
        return new GeoPoint(t.latDeg(), t.lonDeg(), t.relativeAltM());
    }

    private static Map<String, Color> legend() {
        Map<String, Color> m = new LinkedHashMap<>();
        m.put(MISSION, StateColours.of("NORMAL"));
        m.put(ACTING, StateColours.of("STAND_STILL"));
        m.put(LANDING, StateColours.of("GO_ON_PLEASE"));
        m.put(BEFORE, new Color(0x9E9E9E));
        return Collections.unmodifiableMap(m);
    }
}
