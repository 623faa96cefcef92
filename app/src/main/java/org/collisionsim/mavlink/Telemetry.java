package org.collisionsim.mavlink;

import io.dronefleet.mavlink.ardupilotmega.EkfStatusReport;
import io.dronefleet.mavlink.common.GlobalPositionInt;
import io.dronefleet.mavlink.common.MissionCurrent;
import io.dronefleet.mavlink.common.MissionItemReached;
import io.dronefleet.mavlink.common.Statustext;
import io.dronefleet.mavlink.minimal.Heartbeat;
import io.dronefleet.mavlink.minimal.MavAutopilot;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Consumer;
import org.collisionsim.clock.SimClock;
import org.collisionsim.api.GeoPoint;

/**
 * One drone's telemetry folded into a {@link DroneState} snapshot (HEARTBEAT, GLOBAL_POSITION_INT, EKF_STATUS_REPORT,
 * MISSION_CURRENT, MISSION_ITEM_REACHED, STATUSTEXT), told to its listeners as it changes; and the vehicle's own
 * clock (time_boot_ms) against the run's. A waypoint is reached when MISSION_ITEM_REACHED says so, or when AUTO
 * moves MISSION_CURRENT on to the next item by itself: ArduCopter sends the report once, and a lossy link loses it.
 */
public final class Telemetry {

    private static final int EKF_POS_HORIZ_ABS = 16;
    private static final int EKF_CONST_POS_MODE = 128;
    private static final int MODE_FLAG_SAFETY_ARMED = 128;

    private final int id;
    private final SimClock clock;
    private final Consumer<String> warnings;
    private final List<DroneListener> listeners = new ArrayList<>();
    private final VehicleClockRate clockRate = new VehicleClockRate();
    private DroneState state = new DroneState(new GeoPoint(0, 0, 0), 0, 0, 0, 0, 0, CopterMode.UNKNOWN, false, false,
            -1, -1, -1);
    private boolean online;
    private String lastStatusText = "";
    private double vehicleClockRate = Double.NaN;
    private long vehicleBootMs = -1;
    private long positionReports;
    /** The item a MISSION_SET_CURRENT asked for until MISSION_CURRENT shows it, else -1. */
    private int orderedCurrent = -1;
    /** The previous position report's altitude above home and vehicle time, for the vertical speed. */
    private long altBootMs = -1;
    private int altMm;
    private double velocityDownMps;

    Telemetry(int id, SimClock clock, Consumer<String> warnings) {
        this.id = id;
        this.clock = clock;
        this.warnings = warnings;
    }

    public DroneState state() {
        return state;
    }

    /** A HEARTBEAT has been received from this drone. */
    public boolean online() {
        return online;
    }

    /** The last STATUSTEXT the drone sent (e.g. why it refused to arm), or "". */
    public String lastStatusText() {
        return lastStatusText;
    }

    /** The vehicle's own time since boot in its latest position report (time_boot_ms), or -1 before one. */
    public long vehicleBootMs() {
        return vehicleBootMs;
    }

    /**
     * Vehicle seconds per simulated second, measured from GLOBAL_POSITION_INT.time_boot_ms, or NaN until ten
     * simulated seconds of telemetry; under 1 when the vehicle could not keep up with the requested speed-up.
     */
    public double vehicleClockRate() {
        return vehicleClockRate;
    }

    /**
     * GLOBAL_POSITION_INT reports with a position received so far: what a benchmark counts, since several may arrive
     * at one instant of the run's clock (a socket read holds a burst) and so stamp the state alike.
     */
    public long positionReports() {
        return positionReports;
    }

    public void addListener(DroneListener listener) {
        listeners.add(listener);
    }

    /**
     * A MISSION_SET_CURRENT to {@code seq} was ordered: MISSION_CURRENT moving on to it is that order, not the
     * previous item reached.
     */
    void currentOrdered(int seq) {
        orderedCurrent = seq;
    }

    /** Folds one payload in; true when it was the drone's first HEARTBEAT (it is online from now on). */
    boolean handle(Object payload) {
        DroneState s = state;
        DroneState next = s;
        boolean cameOnline = false;
        if (payload instanceof Heartbeat hb) {
            if (hb.autopilot().entry() == MavAutopilot.MAV_AUTOPILOT_INVALID) {
                return false; // another ground station
            }
            boolean armed = (hb.baseMode().value() & MODE_FLAG_SAFETY_ARMED) != 0;
            next = new DroneState(s.position(), s.relativeAltM(), s.velocityNorthMps(), s.velocityEastMps(),
                    s.velocityDownMps(), s.headingDeg(), CopterMode.of(hb.customMode()), armed, s.gpsReady(),
                    s.currentWaypoint(), s.lastReachedWaypoint(), s.positionNanos());
            cameOnline = !online;
            online = true;
        } else if (payload instanceof GlobalPositionInt p) {
            clockRate.sample(p.timeBootMs(), clock.nanos());
            vehicleBootMs = p.timeBootMs();
            vehicleClockRate = clockRate.rate();
            if (p.lat() == 0 && p.lon() == 0) {
                return false; // ArduCopter's "no position yet", sent for the first seconds after boot
            }
            if (Math.abs((long) p.lat()) > 900_000_000 || Math.abs((long) p.lon()) > 1_800_000_000) {
                return false; // a corrupt frame with a valid checksum (found by fuzzing): no position at all
            }
            positionReports++;
            double heading = p.hdg() == 0xFFFF ? s.headingDeg() : p.hdg() / 100.0;
            next = new DroneState(new GeoPoint(p.lat() / 1e7, p.lon() / 1e7, p.alt() / 1000.0),
                    p.relativeAlt() / 1000.0, p.vx() / 100.0, p.vy() / 100.0, velocityDown(p), heading, s.mode(),
                    s.armed(), s.gpsReady(), s.currentWaypoint(), s.lastReachedWaypoint(), clock.nanos());
        } else if (payload instanceof EkfStatusReport ekf) {
            int flags = ekf.flags().value();
            boolean ready = (flags & EKF_POS_HORIZ_ABS) != 0 && (flags & EKF_CONST_POS_MODE) == 0;
            next = new DroneState(s.position(), s.relativeAltM(), s.velocityNorthMps(), s.velocityEastMps(),
                    s.velocityDownMps(), s.headingDeg(), s.mode(), s.armed(), ready, s.currentWaypoint(),
                    s.lastReachedWaypoint(), s.positionNanos());
        } else if (payload instanceof MissionCurrent mc) {
            int from = s.currentWaypoint();
            // AUTO moved on to the next item by itself: the item was reached, even if its one report was lost
            boolean reached = mc.seq() == from + 1 && from >= 1 && s.mode() == CopterMode.AUTO
                    && mc.seq() != orderedCurrent && s.lastReachedWaypoint() < from;
            if (mc.seq() == orderedCurrent) {
                orderedCurrent = -1;
            }
            next = new DroneState(s.position(), s.relativeAltM(), s.velocityNorthMps(), s.velocityEastMps(),
                    s.velocityDownMps(), s.headingDeg(), s.mode(), s.armed(), s.gpsReady(), mc.seq(),
                    reached ? from : s.lastReachedWaypoint(), s.positionNanos());
            if (reached) {
                notify(l -> l.onWaypointReached(from));
            }
        } else if (payload instanceof MissionItemReached r) {
            next = new DroneState(s.position(), s.relativeAltM(), s.velocityNorthMps(), s.velocityEastMps(),
                    s.velocityDownMps(), s.headingDeg(), s.mode(), s.armed(), s.gpsReady(), s.currentWaypoint(),
                    r.seq(), s.positionNanos());
            if (r.seq() != s.lastReachedWaypoint()) {
                notify(l -> l.onWaypointReached(r.seq()));
            }
        } else if (payload instanceof Statustext t) {
            lastStatusText = t.text();
            notify(l -> l.onStatusText(t.severity().value(), t.text()));
        }
        if (!next.equals(s)) {
            state = next;
            DroneState published = next;
            notify(l -> l.onState(published));
        }
        return cameOnline;
    }

    /**
     * The vertical speed as the altitude's rate between position reports, on the vehicle's clock. vz is not read:
     * 3.5.7 sends it positive up, against the MAVLink spec that newer firmware follows (docs/orders-notes.md), and
     * nothing in the messages says which a vehicle does.
     */
    private double velocityDown(GlobalPositionInt p) {
        long bootMs = p.timeBootMs();
        if (altBootMs >= 0 && bootMs > altBootMs) {
            velocityDownMps = -(p.relativeAlt() - altMm) / (double) (bootMs - altBootMs);
        } else if (bootMs < altBootMs) {
            velocityDownMps = 0; // the vehicle restarted: no rate across that
        }
        if (bootMs != altBootMs) {
            altBootMs = bootMs;
            altMm = p.relativeAlt();
        }
        return velocityDownMps;
    }

    private void notify(Consumer<DroneListener> call) {
        for (int i = 0; i < listeners.size(); i++) { // no iterator: this runs for every position report
            try {
                call.accept(listeners.get(i));
            } catch (RuntimeException e) {
                warnings.accept("listener of drone " + id + " failed: " + e);
            }
        }
    }
}
