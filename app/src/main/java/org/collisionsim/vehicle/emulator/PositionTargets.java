package org.collisionsim.vehicle.emulator;

import io.dronefleet.mavlink.common.MavFrame;
import io.dronefleet.mavlink.common.PositionTargetTypemask;
import io.dronefleet.mavlink.common.SetPositionTargetGlobalInt;
import io.dronefleet.mavlink.common.SetPositionTargetLocalNed;
import io.dronefleet.mavlink.util.EnumValue;

/**
 * SET_POSITION_TARGET_LOCAL_NED and SET_POSITION_TARGET_GLOBAL_INT as 3.5's GCS_MAVLink reads them: the type mask
 * picks a velocity (velocity used, position and acceleration ignored) or a position (position used, velocity and
 * acceleration ignored); a velocity in MAV_FRAME_LOCAL_NED / LOCAL_OFFSET_NED is north-east-down, in BODY_NED /
 * BODY_OFFSET_NED it is turned by the heading first; a global position is relative to home in
 * GLOBAL_RELATIVE_ALT(_INT), above mean sea level in GLOBAL_INT. Every target outside GUIDED is ignored, as 3.5 does
 * ({@link Guided}), and SITL acknowledges none of them. Not modelled, so ignored too: a position in the local
 * frames, a position with a velocity, accelerations, other frames (3.5 flies or refuses some of them). Conversion
 * from the MAVLink messages is the emulator's own, independent of the controller's.
 *
 * @param position where the copter heads (the body frame's heading)
 * @param frame    the local frame a global position is taken into
 * @param guided   who flies the targets
 */
record PositionTargets(PositionController position, LocalFrame frame, Guided guided) {

    /** What the copter does with a target: only GUIDED flies it. */
    interface Guided {

        /** A velocity, east-north-up m/s. */
        void flyVelocity(double eastMps, double northMps, double upMps, long nowNanos);

        /** A position in the local frame. */
        void flyTo(LocalPoint p);
    }

    private enum Use { VELOCITY, POSITION, NOTHING }

    void onLocalNed(SetPositionTargetLocalNed t, long nowNanos) {
        MavFrame f = t.coordinateFrame().entry();
        boolean body = f == MavFrame.MAV_FRAME_BODY_NED || f == MavFrame.MAV_FRAME_BODY_OFFSET_NED;
        boolean local = f == MavFrame.MAV_FRAME_LOCAL_NED || f == MavFrame.MAV_FRAME_LOCAL_OFFSET_NED;
        if ((body || local) && use(t.typeMask()) == Use.VELOCITY) {
            // body frame: x forward, y right, turned to north-east by the heading
            double yaw = body ? Math.toRadians(position.headingDeg()) : 0;
            double north = t.vx() * Math.cos(yaw) - t.vy() * Math.sin(yaw);
            double east = t.vx() * Math.sin(yaw) + t.vy() * Math.cos(yaw);
            guided.flyVelocity(east, north, -t.vz(), nowNanos);
        }
    }

    void onGlobalInt(SetPositionTargetGlobalInt t, long nowNanos) {
        MavFrame f = t.coordinateFrame().entry();
        boolean relative = f == MavFrame.MAV_FRAME_GLOBAL_RELATIVE_ALT_INT
                || f == MavFrame.MAV_FRAME_GLOBAL_RELATIVE_ALT;
        if (!relative && f != MavFrame.MAV_FRAME_GLOBAL_INT) {
            return;
        }
        switch (use(t.typeMask())) {
            case VELOCITY -> guided.flyVelocity(t.vy(), t.vx(), -t.vz(), nowNanos);
            case POSITION -> guided.flyTo(new LocalPoint(frame.eastM(t.lonInt() / 1e7), frame.northM(t.latInt() / 1e7),
                    relative ? t.alt() : t.alt() - frame.home().altM()));
            case NOTHING -> {
            }
        }
    }

    /** 3.5 takes a group (position, velocity, acceleration) as ignored only when all three of its bits are set. */
    private static Use use(EnumValue<PositionTargetTypemask> mask) {
        boolean position = !mask.flagsEnabled(PositionTargetTypemask.POSITION_TARGET_TYPEMASK_X_IGNORE,
                PositionTargetTypemask.POSITION_TARGET_TYPEMASK_Y_IGNORE,
                PositionTargetTypemask.POSITION_TARGET_TYPEMASK_Z_IGNORE);
        boolean velocity = !mask.flagsEnabled(PositionTargetTypemask.POSITION_TARGET_TYPEMASK_VX_IGNORE,
                PositionTargetTypemask.POSITION_TARGET_TYPEMASK_VY_IGNORE,
                PositionTargetTypemask.POSITION_TARGET_TYPEMASK_VZ_IGNORE);
        boolean acceleration = !mask.flagsEnabled(PositionTargetTypemask.POSITION_TARGET_TYPEMASK_AX_IGNORE,
                PositionTargetTypemask.POSITION_TARGET_TYPEMASK_AY_IGNORE,
                PositionTargetTypemask.POSITION_TARGET_TYPEMASK_AZ_IGNORE);
        if (acceleration || position == velocity) {
            return Use.NOTHING;
        }
        return velocity ? Use.VELOCITY : Use.POSITION;
    }
}
