package org.collisionsim.vehicle.emulator;

import java.io.IOException;
import java.net.InetSocketAddress;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ScheduledFuture;
import org.collisionsim.clock.SimScheduler;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.mavlink.DroneState;
import org.collisionsim.vehicle.LinkFaults;
import org.collisionsim.vehicle.MavEndpoint;
import org.collisionsim.vehicle.MemoryLink;
import org.collisionsim.vehicle.Vehicle;
import org.collisionsim.vehicle.VehicleBackend;

/**
 * The built-in emulator as a run's vehicles, on the run's event loop whatever its pace: each copter behind an
 * in-memory {@link MemoryLink} (the same MAVLink bytes a socket would carry, through the same codecs), every copter
 * advanced by one physics tick event (in the order they were started), each answering a frame as soon as it
 * arrives. A paced run and a virtual one therefore compute the same flight.
 */
public final class EmulatedBackend implements VehicleBackend {

    public static final String NAME = "emulated";

    private final SimScheduler scheduler;
    private final EmulatorOptions options;
    private final Duration linkLatency;
    private final LinkFaults faults;
    /** Each copter's link draws its faults from its own stream of the seed, split off in the order they start. */
    private final SplittableRandom faultStreams;
    private final CopterMaker maker;
    private final List<VirtualCopter> live = new ArrayList<>();
    private final ScheduledFuture<?> ticks;

    /** Mixed into the run's seed for the links' faults, apart from its other random draws. */
    private static final long FAULT_STREAM = 0x5eed_fa17_11c0_0001L;

    /** @param linkLatency how long a MAVLink frame takes each way (loopback UDP: well under a millisecond) */
    public EmulatedBackend(SimScheduler scheduler, EmulatorOptions options, Duration linkLatency) {
        this(scheduler, options, linkLatency, LinkFaults.NONE, 0);
    }

    /** As above, every copter's link with {@code faults}, drawn from streams of {@code seed}. */
    public EmulatedBackend(SimScheduler scheduler, EmulatorOptions options, Duration linkLatency,
                                  LinkFaults faults, long seed) {
        this.scheduler = scheduler;
        this.options = options;
        this.linkLatency = linkLatency;
        this.faults = faults;
        this.faultStreams = new SplittableRandom(seed ^ FAULT_STREAM);
        this.maker = new CopterMaker(options);
        this.ticks = scheduler.every(CopterPort.PHYSICS_TICK, this::tick);
    }

    @Override
    public String name() {
        return NAME;
    }

    /** A copter on its own in-memory link; {@code controllerUdp} has no meaning here. */
    @Override
    public Vehicle create(int droneId, GeoPoint home, double headingDeg, InetSocketAddress controllerUdp) {
        return new VirtualCopter(droneId, home, headingDeg);
    }

    @Override
    public synchronized void close() {
        ticks.cancel(false);
        List.copyOf(live).forEach(VirtualCopter::close);
    }

    private synchronized void tick() {
        long now = scheduler.clock().nanos();
        for (VirtualCopter c : List.copyOf(live)) {
            c.advance(now);
        }
    }

    /** One emulated copter as a vehicle; touched only by events of the run's schedule once started. */
    private final class VirtualCopter implements EmulatedCopterVehicle {
        private final int droneId;
        private final GeoPoint home;
        private final double headingDeg;
        private final CompletableFuture<String> died = new CompletableFuture<>();
        private MemoryLink link;
        private CopterPort port;
        private volatile DroneState state;
        private boolean closed;

        VirtualCopter(int droneId, GeoPoint home, double headingDeg) {
            this.droneId = droneId;
            this.home = home;
            this.headingDeg = headingDeg;
        }

        @Override
        public int droneId() {
            return droneId;
        }

        @Override
        public void start() throws IOException {
            synchronized (EmulatedBackend.this) {
                if (closed) {
                    throw new IOException("drone " + droneId + ": vehicle already closed");
                }
                if (port != null) {
                    return;
                }
                port = new CopterPort(maker.make(home, headingDeg, options, scheduler.clock().nanos()));
                state = port.copter().snapshot();
                link = new MemoryLink(scheduler, linkLatency, faults, faultStreams.split());
                link.vehicleReceives(this::received);
                live.add(this);
            }
        }

        @Override
        public MavEndpoint endpoint() {
            if (link == null) {
                throw new IllegalStateException("drone " + droneId + " not started");
            }
            return new MavEndpoint.Memory(link);
        }

        @Override
        public CompletableFuture<String> died() {
            return died;
        }

        @Override
        public DroneState state() {
            return state;
        }

        private void received(byte[] frame) {
            if (!closed) {
                port.received(frame, frame.length, scheduler.clock().nanos());
                flush();
            }
        }

        void advance(long nowNanos) {
            try {
                port.copter().advanceTo(nowNanos);
                flush();
                state = port.copter().snapshot();
            } catch (RuntimeException e) {
                died.complete("drone " + droneId + ": emulated copter failed: " + e);
                close();
            }
        }

        private void flush() {
            for (byte[] frame : port.outgoing()) {
                link.sendToController(frame);
            }
        }

        @Override
        public void close() {
            synchronized (EmulatedBackend.this) {
                closed = true;
                live.remove(this);
                if (link != null) {
                    link.close();
                }
            }
        }
    }
}
