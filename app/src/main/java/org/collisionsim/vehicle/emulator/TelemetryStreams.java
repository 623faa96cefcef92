package org.collisionsim.vehicle.emulator;

import io.dronefleet.mavlink.ardupilotmega.EkfStatusReport;
import io.dronefleet.mavlink.common.Attitude;
import io.dronefleet.mavlink.common.GlobalPositionInt;
import io.dronefleet.mavlink.common.RequestDataStream;
import io.dronefleet.mavlink.common.SysStatus;
import io.dronefleet.mavlink.common.VfrHud;
import io.dronefleet.mavlink.minimal.Heartbeat;
import io.dronefleet.mavlink.minimal.MavAutopilot;
import io.dronefleet.mavlink.minimal.MavState;
import io.dronefleet.mavlink.minimal.MavType;
import io.dronefleet.mavlink.util.EnumValue;
import org.collisionsim.api.GeoPoint;

/**
 * What the copter sends unasked (GCS_MAVLink's stream sending in 3.5): a HEARTBEAT every second from boot, and the
 * requested streams ({@link StreamRates}) with the messages 3.5 puts in each: EXTENDED_STATUS = SYS_STATUS +
 * MISSION_CURRENT, POSITION = GLOBAL_POSITION_INT, EXTRA1 = ATTITUDE, EXTRA2 = VFR_HUD, EXTRA3 = EKF_STATUS_REPORT.
 * GLOBAL_POSITION_INT.vz is positive while climbing as 3.5.7 sends it, or positive down as the MAVLink spec says
 * (newer firmware); VFR_HUD.climb is positive up in both.
 */
final class TelemetryStreams {

    private static final long HEARTBEAT_PERIOD_NANOS = 1_000_000_000L;
    /** EKF_STATUS_REPORT flags SITL reports while the GPS warms up, and once it has an absolute position. */
    private static final int EKF_FLAGS_WARMING_UP = 229;
    private static final int EKF_FLAGS_READY = 895;
    /** HEARTBEAT base_mode bits (MAV_MODE_FLAG) that ArduCopter sets. */
    private static final int MODE_FLAG_GUIDED_ENABLED = 8;
    private static final int MODE_FLAG_STABILIZE_ENABLED = 16;
    private static final int MODE_FLAG_MANUAL_INPUT_ENABLED = 64;
    private static final int MODE_FLAG_SAFETY_ARMED = 128;
    /** A fully charged 3S battery, as SITL reports it (mV, cA). */
    private static final int BATTERY_MV = 12600;
    private static final int ARMED_CURRENT_CA = 1500;

    private final long bootNanos;
    private final EkfWarmUp ekf;
    private final LocalFrame frame;
    private final PositionController position;
    private final FlightModes modes;
    private final MissionServer mission;
    private final Outbox outbox;
    private final GpsNoise gps;
    /** +1 when GLOBAL_POSITION_INT.vz is positive up (3.5.7), -1 when positive down (the spec). */
    private final int vzPerUp;
    private final StreamRates rates = new StreamRates();
    private long nextHeartbeatNanos;

    TelemetryStreams(long bootNanos, EkfWarmUp ekf, LocalFrame frame, PositionController position, FlightModes modes,
                     MissionServer mission, Outbox outbox, GpsNoise gps, boolean vzPositiveUp) {
        this.bootNanos = bootNanos;
        this.ekf = ekf;
        this.frame = frame;
        this.position = position;
        this.modes = modes;
        this.mission = mission;
        this.outbox = outbox;
        this.gps = gps;
        this.vzPerUp = vzPositiveUp ? 1 : -1;
        this.nextHeartbeatNanos = bootNanos;
    }

    /** REQUEST_DATA_STREAM: takes effect at once, so a newly started stream sends now. */
    void onRequestDataStream(RequestDataStream r, long nowNanos) {
        rates.request(r.reqStreamId(), r.reqMessageRate(), r.startStop() != 0, nowNanos);
        emitDue(nowNanos);
    }

    /** Queues what is due at this time; called at every physics step and after every handled message. */
    void emitDue(long nowNanos) {
        if (nowNanos >= nextHeartbeatNanos) {
            outbox.send(heartbeat());
            nextHeartbeatNanos += HEARTBEAT_PERIOD_NANOS;
        }
        for (StreamRates.Stream s : StreamRates.Stream.values()) {
            if (rates.takeDue(s, nowNanos)) {
                emit(s, nowNanos);
            }
        }
    }

    private void emit(StreamRates.Stream stream, long nowNanos) {
        double headingDeg = position.headingDeg();
        switch (stream) {
            case EXTENDED_STATUS -> {
                outbox.send(SysStatus.builder().voltageBattery(BATTERY_MV)
                        .currentBattery(modes.armed() ? ARMED_CURRENT_CA : 0).batteryRemaining(100).load(100).build());
                mission.sendCurrent();
            }
            case POSITION -> outbox.send(globalPosition(nowNanos));
            case EXTRA1 -> outbox.send(Attitude.builder().timeBootMs(bootMillis(nowNanos))
                    .yaw((float) Math.toRadians(headingDeg > 180 ? headingDeg - 360 : headingDeg)).build());
            case EXTRA2 -> {
                float groundSpeed = (float) position.groundSpeedMps();
                // no wind in the air data: airspeed is ground speed
                outbox.send(VfrHud.builder().groundspeed(groundSpeed).airspeed(groundSpeed)
                        .heading((int) Math.round(headingDeg) % 360).throttle(modes.armed() ? 50 : 0)
                        .alt((float) (frame.home().altM() + position.upM())).climb((float) position.velUpMps())
                        .build());
            }
            case EXTRA3 -> outbox.send(EkfStatusReport.builder()
                    .flags(EnumValue.create(ekf.ready(nowNanos) ? EKF_FLAGS_READY : EKF_FLAGS_WARMING_UP))
                    .velocityVariance(0.01f).posHorizVariance(0.01f).posVertVariance(0.01f).compassVariance(0.01f)
                    .build());
        }
    }

    private Heartbeat heartbeat() {
        FlightMode mode = modes.mode();
        int base = FlightMode.CUSTOM_MODE_ENABLED | MODE_FLAG_STABILIZE_ENABLED | MODE_FLAG_MANUAL_INPUT_ENABLED;
        if (mode.guided()) {
            base |= MODE_FLAG_GUIDED_ENABLED;
        }
        if (modes.armed()) {
            base |= MODE_FLAG_SAFETY_ARMED;
        }
        return Heartbeat.builder().type(MavType.MAV_TYPE_QUADROTOR).autopilot(MavAutopilot.MAV_AUTOPILOT_ARDUPILOTMEGA)
                .baseMode(EnumValue.create(base)).customMode(mode.customMode())
                .systemStatus(modes.armed() ? MavState.MAV_STATE_ACTIVE : MavState.MAV_STATE_STANDBY)
                .mavlinkVersion(3).build();
    }

    private GlobalPositionInt globalPosition(long nowNanos) {
        double[] error = gps.at(nowNanos);
        GeoPoint p = frame.toGeo(position.eastM() + error[0], position.northM() + error[1], position.upM());
        int hdg = (int) Math.round(position.headingDeg() * 100) % 36000;
        return GlobalPositionInt.builder().timeBootMs(bootMillis(nowNanos)).lat((int) Math.round(p.latDeg() * 1e7))
                .lon((int) Math.round(p.lonDeg() * 1e7)).alt((int) Math.round(p.altM() * 1000))
                .relativeAlt((int) Math.round(position.upM() * 1000))
                .vx((int) Math.round(position.velNorthMps() * 100)).vy((int) Math.round(position.velEastMps() * 100))
                .vz((int) Math.round(vzPerUp * position.velUpMps() * 100)).hdg(hdg).build();
    }

    private long bootMillis(long nowNanos) {
        return (nowNanos - bootNanos) / 1_000_000L;
    }
}
