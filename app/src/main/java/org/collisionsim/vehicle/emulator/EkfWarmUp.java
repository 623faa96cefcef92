package org.collisionsim.vehicle.emulator;

/**
 * When the EKF has a usable absolute position: SITL's GPS and EKF need a while after boot, during which arming and
 * the position modes are refused and EKF_STATUS_REPORT says so.
 *
 * @param bootNanos   simulated time the copter booted at
 * @param warmUpNanos how long after boot the position becomes usable
 */
record EkfWarmUp(long bootNanos, long warmUpNanos) {

    boolean ready(long nowNanos) {
        return nowNanos - bootNanos >= warmUpNanos;
    }
}
