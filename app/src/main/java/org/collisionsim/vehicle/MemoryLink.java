package org.collisionsim.vehicle;

import java.time.Duration;
import java.util.function.Consumer;
import java.util.random.RandomGenerator;
import org.collisionsim.clock.SimScheduler;

/**
 * The MAVLink byte stream between one vehicle and the controller without a socket, for virtual time: each frame
 * is delivered whole, in order, after a fixed simulated latency, as an event of the run's schedule. The frames are
 * the same bytes the UDP and TCP links carry, through the same codecs on both sides. {@link LinkFaults} make it
 * lossy, late, duplicating and reordering, drawn from the link's own random stream.
 */
public final class MemoryLink {

    private final SimScheduler scheduler;
    private final Duration latency;
    private final LinkFaults faults;
    /** Whether any fault is set: the receive path of every frame asks, so the answer is kept, not recomputed. */
    private final boolean faulty;
    private final long faultsFromNanos;
    private final RandomGenerator random;
    private volatile Consumer<byte[]> toController = frame -> { };
    private volatile Consumer<byte[]> toVehicle = frame -> { };
    private volatile boolean closed;

    public MemoryLink(SimScheduler scheduler, Duration latency) {
        this(scheduler, latency, LinkFaults.NONE, null);
    }

    /** @param random the link's own stream of draws (unused without faults) */
    public MemoryLink(SimScheduler scheduler, Duration latency, LinkFaults faults, RandomGenerator random) {
        if (latency.isNegative()) {
            throw new IllegalArgumentException("latency must not be negative, got " + latency);
        }
        this.scheduler = scheduler;
        this.latency = latency;
        this.faults = faults;
        this.faulty = !faults.none();
        this.faultsFromNanos = faults.after().toNanos();
        this.random = random;
    }


    /** Where the frames the vehicle sends arrive (the controller's side). */
    public void controllerReceives(Consumer<byte[]> receiver) {
        toController = receiver;
    }

    /** Where the frames the controller sends arrive (the vehicle's side). */
    public void vehicleReceives(Consumer<byte[]> receiver) {
        toVehicle = receiver;
    }

    /** The vehicle sends one frame. */
    public void sendToController(byte[] frame) {
        deliver(frame, true);
    }

    /** The controller sends one frame. */
    public void sendToVehicle(byte[] frame) {
        deliver(frame, false);
    }

    /** Nothing more is carried either way (a frame on its way is lost). */
    public void close() {
        closed = true;
    }

    private void deliver(byte[] frame, boolean upward) {
        if (closed) {
            return;
        }
        if (!faulty || scheduler.clock().nanos() < faultsFromNanos) {
            arrive(frame, upward, latency);
            return;
        }
        if (draw(faults.lossP())) {
            return;
        }
        int copies = draw(faults.duplicateP()) ? 2 : 1;
        for (int i = 0; i < copies; i++) {
            Duration late = latency.plus(faults.delay());
            if (!faults.jitter().isZero()) {
                late = late.plusNanos((long) (random.nextDouble() * faults.jitter().toNanos()));
            }
            if (draw(faults.reorderP())) {
                late = late.plus(faults.reorderHold());
            }
            arrive(frame, upward, late);
        }
    }

    /** Draws only for a fault that is set: a fault left at 0 takes nothing from the stream. */
    private boolean draw(double p) {
        return p > 0 && random.nextDouble() < p;
    }

    private void arrive(byte[] frame, boolean upward, Duration after) {
        scheduler.after(after, () -> {
            if (!closed) {
                (upward ? toController : toVehicle).accept(frame);
            }
        });
    }
}
