package org.collisionsim.testkit;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.ByteBuffer;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.collisionsim.api.ConfiguredProtocol;
import org.collisionsim.api.Datagram;
import org.collisionsim.api.DroneContext;
import org.collisionsim.api.DroneProtocol;
import org.collisionsim.api.DroneStats;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.api.OrderOutcome;
import org.collisionsim.api.Protocol;
import org.junit.jupiter.api.Test;

/** The kit as a researcher's test uses it: a protocol that says hello every second and stops on a close hello. */
class SwarmTest {

    private static final GeoPoint HOME = new GeoPoint(39.48, -0.34, 0);

    /** Hellos every second from the start; a drone that hears one from within 50 m during the test stops. */
    static final class Hello implements DroneProtocol {
        final DroneContext drone;
        final List<Integer> heardFrom = new ArrayList<>();
        long sent;
        boolean testOn;
        String stopped = "";

        Hello(DroneContext drone) {
            this.drone = drone;
        }

        @Override
        public void start() {
            drone.every(Duration.ofSeconds(1), () -> {
                for (Datagram d : drone.radio().receive()) {
                    heardFrom.add(d.senderId());
                    double distanceM = d.payload().getDouble(0);
                    if (testOn && distanceM < 50 && stopped.isEmpty()) {
                        stopped = "pending";
                        drone.stop().thenAccept(o -> stopped = o.toString());
                    }
                }
                ByteBuffer b = ByteBuffer.allocate(8).putDouble(0, drone.state().utm().northingM());
                sent += drone.radio().send(b) ? 1 : 0;
            });
        }

        @Override
        public void testStarted() {
            testOn = true;
        }

        @Override
        public DroneStats stats(long untilNanos) {
            return new DroneStats(Map.of(), Map.of("sent", sent, "heard", (long) heardFrom.size()));
        }
    }

    private static Protocol hello() {
        return new ConfiguredProtocol("hello", Map.of(), true, Hello::new);
    }

    private static GeoPoint north(double metres) {
        return FakeDrone.offset(HOME, 0, metres, 20);
    }

    @Test
    void broadcastsReachTheOtherDronesInRangeAtTheClocksTimeAndOrdersAreRecordedAndAnswered() {
        Swarm swarm = new Swarm(hello(), List.of(north(0), north(30), north(500)), 100);
        swarm.start();
        swarm.advance(Duration.ZERO); // "every" runs at once: the first hellos are on the air
        assertThat(swarm.radio(1).sent()).hasSize(1);
        swarm.advance(Duration.ofSeconds(1));
        Hello one = (Hello) swarm.protocolOn(1);
        Hello three = (Hello) swarm.protocolOn(3);
        assertThat(one.heardFrom).containsExactly(2); // 30 m away; drone 3 is 500 m away, out of range
        assertThat(three.heardFrom).isEmpty();
        assertThat(swarm.clock().nowNanos()).isEqualTo(1_000_000_000L);

        swarm.startTest();
        assertThat(swarm.drone(2).testStartNanos()).isEqualTo(1_000_000_000L);
        swarm.advance(Duration.ofSeconds(1));
        // drone 1 heard drone 2's hello, which carries 30 m of northing: it stops
        assertThat(swarm.drone(1).orders()).extracting(FakeDrone.Order::kind)
                .containsExactly(FakeDrone.Order.Kind.STOP);
        assertThat(one.stopped).isEqualTo("DONE");

        Map<Integer, DroneStats> stats = swarm.finishTest();
        assertThat(stats.get(3).counters()).containsEntry("sent", 3L).containsEntry("heard", 0L);
        assertThat(swarm.radio(1).send(ByteBuffer.allocate(1))).as("the radio is off after the test").isFalse();
    }

    @Test
    void aDatagramToOneDroneReachesItAlone() {
        Swarm swarm = new Swarm(hello(), List.of(north(0), north(30), north(60)));
        swarm.start();
        swarm.radio(1).sendTo(3, ByteBuffer.allocate(8));
        assertThat(swarm.radio(1).destinations()).containsExactly(3);
        assertThat(swarm.radio(3).receive()).extracting(Datagram::senderId).containsExactly(1);
        assertThat(swarm.radio(2).receive()).isEmpty();
        assertThatThrownBy(() -> swarm.radio(1).sendTo(4, ByteBuffer.allocate(1)))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("1 to 3");
        assertThatThrownBy(() -> swarm.radio(1).sendTo(1, ByteBuffer.allocate(1)))
                .isInstanceOf(IllegalArgumentException.class);
    }

    @Test
    void aRefusedOrderAndTimersThatAreCancelledOrDueAtTheSameTime() {
        ManualClock clock = new ManualClock();
        FakeDrone d = new FakeDrone(7, clock, HOME, new FakeRadio());
        d.answerOrdersWith(new OrderOutcome(OrderOutcome.Status.REFUSED, "not armable"));
        List<String> seen = new ArrayList<>();
        d.land().thenAccept(o -> seen.add("land " + o));
        assertThat(seen).as("answered when the clock runs, never inline").isEmpty();
        var cancelled = d.after(Duration.ofMillis(500), () -> seen.add("never"));
        d.after(Duration.ofMillis(500), () -> seen.add("first at 500"));
        d.after(Duration.ofMillis(500), () -> seen.add("second at 500"));
        cancelled.cancel();
        clock.advance(Duration.ofSeconds(1));
        assertThat(seen).containsExactly("land REFUSED (not armable)", "first at 500", "second at 500");
        d.log("hello");
        assertThat(d.logLines()).containsExactly("drone 7: hello");
        assertThatThrownBy(() -> clock.advanceTo(0)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> d.radio().send(ByteBuffer.allocate(2000)))
                .isInstanceOf(IllegalArgumentException.class);
    }

    @Test
    void theLocalProjectionIsMetresAndGoesBothWays() {
        FakeDrone d = new FakeDrone(1, new ManualClock(), HOME, new FakeRadio());
        GeoPoint p = north(100);
        assertThat(d.toUtm(p).northingM()).isCloseTo(100, org.assertj.core.api.Assertions.within(1e-6));
        GeoPoint back = d.toGeo(d.toUtm(new GeoPoint(39.481, -0.339, 12)));
        assertThat(back.latDeg()).isCloseTo(39.481, org.assertj.core.api.Assertions.within(1e-9));
        assertThat(back.lonDeg()).isCloseTo(-0.339, org.assertj.core.api.Assertions.within(1e-9));
        assertThat(back.altM()).isEqualTo(12);
    }
}
