package org.collisionsim.vehicle.emulator;

import io.dronefleet.mavlink.common.CommandLong;
import io.dronefleet.mavlink.common.ParamRequestList;
import io.dronefleet.mavlink.common.ParamRequestRead;
import io.dronefleet.mavlink.common.ParamSet;
import io.dronefleet.mavlink.common.RcChannelsOverride;
import io.dronefleet.mavlink.common.RequestDataStream;
import io.dronefleet.mavlink.common.SetMode;
import io.dronefleet.mavlink.common.SetPositionTargetGlobalInt;
import io.dronefleet.mavlink.common.SetPositionTargetLocalNed;
import java.util.List;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.mavlink.CopterMode;
import org.collisionsim.mavlink.DroneState;

/**
 * A pure model of one ArduCopter V3.5.7 SITL instance as a ground controller sees it: flight modes, arming,
 * take-off, missions, RC throttle override, landing and auto-disarm, and the MAVLink answers SITL gives.
 * No threads or sockets: {@link #advanceTo} integrates the physics on simulated time and {@link #handle} takes one
 * decoded MAVLink payload; both queue the payloads the copter sends, which {@link #drainOutgoing} hands over.
 * Not thread-safe: one driver owns it.
 *
 * <p>This class only wires the parts together along ArduCopter's own seams and routes messages to them:
 * {@link CopterParameters}, {@link MissionServer}, {@link FlightModes} (with {@link LandDetector} and
 * {@link RcThrottle}), {@link PositionTargets}, {@link Navigator}, {@link PositionController} and
 * {@link TelemetryStreams}.
 */
public final class EmulatedCopter {

    /** Physics steps are at most this long, so that a long advance integrates as finely as a short one. */
    private static final long MAX_STEP_NANOS = 20_000_000L;
    private static final int COMPONENT_ID = 1;
    /** MAVProxy's ids, which the single-argument {@link #handle(Object, long)} assumes the sender has. */
    private static final int MAVPROXY_SYSTEM_ID = 255;
    private static final int MAVPROXY_COMPONENT_ID = 190;

    private final EmulatorOptions options;
    private final LocalFrame frame;
    private final EkfWarmUp ekf;
    private final Outbox outbox = new Outbox();
    private final CopterParameters params;
    private final RcThrottle throttle;
    private final LandDetector ground = new LandDetector();
    private final PositionController position;
    private final MissionServer mission;
    private final Navigator navigator;
    private final FlightModes modes;
    private final PositionTargets targets;
    private final TelemetryStreams telemetry;
    private long now;

    /**
     * @param home       ground position (altitude above mean sea level)
     * @param headingDeg initial heading
     * @param options    firmware behaviour
     * @param bootNanos  simulated time the copter boots at
     */
    public EmulatedCopter(GeoPoint home, double headingDeg, EmulatorOptions options, long bootNanos) {
        this(home, headingDeg, options, bootNanos, WindGusts.calm());
    }

    /** As above, flying in a wind. */
    EmulatedCopter(GeoPoint home, double headingDeg, EmulatorOptions options, long bootNanos, WindGusts wind) {
        this(home, headingDeg, options, bootNanos, wind, GpsNoise.none());
    }

    /** As above, its reported position off by {@code gps}. */
    EmulatedCopter(GeoPoint home, double headingDeg, EmulatorOptions options, long bootNanos, WindGusts wind,
                   GpsNoise gps) {
        this.options = options;
        this.now = bootNanos;
        this.frame = LocalFrame.around(home);
        this.ekf = new EkfWarmUp(bootNanos, options.gpsWarmup().toNanos());
        this.params = new CopterParameters(options.systemId(), outbox);
        this.throttle = new RcThrottle(params);
        this.position = new PositionController(headingDeg, params, wind);
        this.mission = new MissionServer(options.systemId(), options.requestsMissionInt(), home, outbox,
                MAVPROXY_SYSTEM_ID, MAVPROXY_COMPONENT_ID);
        this.navigator = new Navigator(params, position, mission, ground, frame, outbox);
        this.modes = new FlightModes(options, ekf, params, position, navigator, mission, ground, throttle, outbox);
        this.targets = new PositionTargets(position, frame, modes);
        this.telemetry = new TelemetryStreams(bootNanos, ekf, frame, position, modes, mission, outbox, gps,
                options.vzPositiveUp());
        advanceTo(bootNanos);
    }

    /** The system id this copter sends with. */
    public int systemId() {
        return options.systemId();
    }

    public int componentId() {
        return COMPONENT_ID;
    }

    /** Integrates the physics up to the given simulated time, in steps of at most 20 ms, queueing telemetry. */
    public void advanceTo(long simNanos) {
        while (true) {
            telemetry.emitDue(now);
            if (now >= simNanos) {
                return;
            }
            long next = Math.min(simNanos, now + MAX_STEP_NANOS);
            double dt = (next - now) / 1e9;
            now = next;
            step(dt);
        }
    }

    /** {@link #handle(int, int, Object, long)} from a ground station with MAVProxy's ids (255, 190). */
    public void handle(Object payload, long simNanos) {
        handle(MAVPROXY_SYSTEM_ID, MAVPROXY_COMPONENT_ID, payload, simNanos);
    }

    /**
     * Advances to the given time, then reacts to one MAVLink payload from the controller; requests the copter
     * starts (mission items) are addressed to the sender.
     */
    public void handle(int senderSystemId, int senderComponentId, Object payload, long simNanos) {
        advanceTo(simNanos);
        mission.setPeer(senderSystemId, senderComponentId);
        if (payload instanceof SetMode m && addressedToMe(m.targetSystem())) {
            modes.onSetMode(m, now);
        } else if (payload instanceof CommandLong c && addressedToMe(c.targetSystem())) {
            modes.onCommand(c, now);
        } else if (payload instanceof RequestDataStream r && addressedToMe(r.targetSystem())) {
            telemetry.onRequestDataStream(r, now);
        } else if (payload instanceof SetPositionTargetLocalNed t && addressedToMe(t.targetSystem())) {
            targets.onLocalNed(t, now);
        } else if (payload instanceof SetPositionTargetGlobalInt t && addressedToMe(t.targetSystem())) {
            targets.onGlobalInt(t, now);
        } else if (payload instanceof RcChannelsOverride rc && addressedToMe(rc.targetSystem())) {
            throttle.onOverride(rc, now);
        } else if (payload instanceof ParamSet p && addressedToMe(p.targetSystem())) {
            params.onSet(p);
        } else if (payload instanceof ParamRequestRead p && addressedToMe(p.targetSystem())) {
            params.onRequestRead(p);
        } else if (payload instanceof ParamRequestList p && addressedToMe(p.targetSystem())) {
            params.onRequestList();
        } else {
            // the mission protocol's messages; the server ignores the rest, and what is addressed to another copter
            mission.handle(payload, now, modes);
        }
    }

    /** The payloads queued since the last call, oldest first. */
    public List<Object> drainOutgoing() {
        return outbox.drain();
    }

    /** What the copter's own sensors would report now (for tests and the fidelity check). */
    public DroneState snapshot() {
        // DroneState is the product's view of a drone; the mode number is translated at this edge only
        return new DroneState(frame.toGeo(position.eastM(), position.northM(), position.upM()), position.upM(),
                position.velNorthMps(), position.velEastMps(), -position.velUpMps(), position.headingDeg(),
                CopterMode.of(modes.mode().customMode()), modes.armed(), ekf.ready(now), mission.currentSeq(),
                navigator.lastReachedSeq(), now);
    }

    public boolean onGround() {
        return ground.onGround();
    }

    /** Current parameter value by ArduCopter name, or NaN if unknown. */
    public float param(String name) {
        return params.get(name);
    }

    private boolean addressedToMe(int targetSystem) {
        return targetSystem == 0 || targetSystem == options.systemId();
    }

    /** One physics step: the stalled-upload timer, then the copter on the ground or in the air, then the task. */
    private void step(double dt) {
        mission.tick(now);
        if (!modes.armed()) {
            position.stopMoving();
            return;
        }
        if (ground.onGround() && !modes.stepOnGround(now)) {
            return;
        }
        if (position.step(dt, now, throttle.climbRateMps(now))) {
            ground.touchedDown(now);
        }
        navigator.progress(now);
    }
}
