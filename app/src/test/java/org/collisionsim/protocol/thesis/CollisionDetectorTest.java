package org.collisionsim.protocol.thesis;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;
import static org.collisionsim.protocol.thesis.Fixtures.E0;
import static org.collisionsim.protocol.thesis.Fixtures.N0;
import static org.collisionsim.protocol.thesis.Fixtures.at;
import static org.collisionsim.protocol.thesis.Fixtures.beacon;
import static org.collisionsim.protocol.thesis.Fixtures.point;
import static org.collisionsim.protocol.thesis.Fixtures.flying;
import static org.collisionsim.protocol.thesis.Fixtures.holding;
import static org.collisionsim.protocol.thesis.Fixtures.utm;
import static org.collisionsim.protocol.thesis.ProtocolState.EMERGENCY_LAND;
import static org.collisionsim.protocol.thesis.ProtocolState.GO_ON_PLEASE;
import static org.collisionsim.protocol.thesis.ProtocolState.MOVING_ASIDE;
import static org.collisionsim.protocol.thesis.ProtocolState.NORMAL;
import static org.collisionsim.protocol.thesis.ProtocolState.PASSING_BY;
import static org.collisionsim.protocol.thesis.ProtocolState.STAND_STILL;
import static org.collisionsim.protocol.thesis.Transition.T0_RISK;
import static org.collisionsim.protocol.thesis.Transition.T10_PASSED;
import static org.collisionsim.protocol.thesis.Transition.T11_GO_ON_PLEASE_DEADLOCK;
import static org.collisionsim.protocol.thesis.Transition.T12_GO_ON_PLEASE_OTHER_GONE;
import static org.collisionsim.protocol.thesis.Transition.T13_PASS;
import static org.collisionsim.protocol.thesis.Transition.T14_OVERTAKEN;
import static org.collisionsim.protocol.thesis.Transition.T15_PASSING_TIMEOUT;
import static org.collisionsim.protocol.thesis.Transition.T1_THIRD_DRONE;
import static org.collisionsim.protocol.thesis.Transition.T2_OTHERS_GONE;
import static org.collisionsim.protocol.thesis.Transition.T3_STAND_STILL_DEADLOCK;
import static org.collisionsim.protocol.thesis.Transition.T4_STAND_STILL_WAITED;
import static org.collisionsim.protocol.thesis.Transition.T5_GO_ON_PLEASE;
import static org.collisionsim.protocol.thesis.Transition.T6_MOVE_ASIDE;
import static org.collisionsim.protocol.thesis.Transition.T7_MOVING_ASIDE_DEADLOCK;
import static org.collisionsim.protocol.thesis.Transition.T8_MOVING_ASIDE_OTHER_GONE;
import static org.collisionsim.protocol.thesis.Transition.T9_SAFE_POINT_REACHED;

import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.collisionsim.protocol.thesis.Fixtures.RecordingActions;
import org.collisionsim.clock.ManualClock;
import org.collisionsim.api.UtmPoint;
import org.junit.jupiter.api.Test;

/** Every transition 0–15, one by one, on a manual clock. Drone 1 is the lower id, drone 2 the higher. */
class CollisionDetectorTest {

    private static final long S = 1_000_000_000L;
    private static final UtmPoint ME = utm(0, 0);
    private static final UtmPoint HIGHER_AT = utm(100, 0);
    /** The higher drone stopped on my line, heading west past me. */
    private static final Beacon HIGHER_STILL_ON_MY_LINE =
            holding(2, STAND_STILL, 1, HIGHER_AT, utm(-300, 0));
    /** The safe point for that: I am on its line, it heads west, so I go left of it: south. */
    private static final UtmPoint SAFE = utm(0, -(7.5 + SafePoint.MARGIN_M));

    private final ManualClock clock = new ManualClock(100 * S);
    private final RecordingActions actions = new RecordingActions();
    private final CollisionDetector lower = new CollisionDetector(1, ProtocolConfig.defaults(), actions);
    private final CollisionDetector higher = new CollisionDetector(2, ProtocolConfig.defaults(), actions);

    // --- helpers -------------------------------------------------------------------------------------------

    private List<Transition> step(CollisionDetector d, UtmPoint pos, double speedMps, Beacon own, Beacon... others) {
        return stepResuming(d, pos, speedMps, own, null, others);
    }

    /** A step with the path the drone would fly if it resumed now ({@code resume}, null: its own beacon's). */
    private List<Transition> stepResuming(CollisionDetector d, UtmPoint pos, double speedMps, Beacon own,
                                          Beacon resume, Beacon... others) {
        Map<Integer, TimedBeacon> heard = new HashMap<>();
        for (Beacon b : others) {
            heard.put((int) b.droneId(), at(b, clock.nanos()));
        }
        return d.step(clock.nanos(), new DetectorInput(pos, speedMps, own == null ? null : at(own, clock.nanos()),
                resume == null ? null : at(resume, clock.nanos()), heard));
    }

    /** A step of a drone holding its position that would fly {@code resume} if it resumed now. */
    private List<Transition> stepStillResuming(CollisionDetector d, UtmPoint pos, Beacon resume, Beacon... others) {
        return stepResuming(d, pos, 0, holding(d.droneId(), d.state(), d.avoidingId(), pos), resume, others);
    }

    /** A step of a drone holding its position, with the beacon its state implies. */
    private List<Transition> stepStill(CollisionDetector d, UtmPoint pos, Beacon... others) {
        Beacon own = holding(d.droneId(), d.state(), d.avoidingId(), pos);
        return step(d, pos, 0, own, others);
    }

    private void after(long seconds) {
        clock.advance(java.time.Duration.ofSeconds(seconds));
    }

    /** Drone 1 flying east meets drone 2 flying west: transition 0 for drone 1. */
    private void lowerStandsStill() {
        assertThat(step(lower, ME, 10, flying(1, ME, 10, 0), flying(2, HIGHER_AT, -10, 0))).containsExactly(T0_RISK);
    }

    private void lowerMovesAside() {
        lowerStandsStill();
        after(5);
        assertThat(stepStill(lower, ME, HIGHER_STILL_ON_MY_LINE)).containsExactly(T4_STAND_STILL_WAITED, T6_MOVE_ASIDE);
    }

    private void lowerSaysGoOnPlease() {
        lowerMovesAside();
        after(3);
        assertThat(stepStill(lower, SAFE, HIGHER_STILL_ON_MY_LINE)).containsExactly(T9_SAFE_POINT_REACHED);
    }

    /** Drone 2 flying west meets drone 1 flying east, stops, and drone 1 yields at SAFE. */
    private void higherPassesBy() {
        assertThat(step(higher, HIGHER_AT, 10, flying(2, HIGHER_AT, -10, 0), flying(1, ME, 10, 0))).containsExactly(T0_RISK);
        after(5);
        assertThat(stepStill(higher, HIGHER_AT, holding(1, GO_ON_PLEASE, 2, SAFE)))
                .containsExactly(T4_STAND_STILL_WAITED, T13_PASS);
    }

    // --- transitions ---------------------------------------------------------------------------------------

    @Test
    void t0RiskFoundStopsTheDrone() {
        lowerStandsStill();
        assertThat(lower.state()).isEqualTo(STAND_STILL);
        assertThat(lower.avoidingId()).isEqualTo(2);
        assertThat(actions.orders).containsExactly("stop");
    }

    @Test
    void t0ABeaconSayingItsSenderAvoidsMeStopsTheDrone() {
        Beacon farButAvoidingMe = holding(2, STAND_STILL, 1, utm(1000, 0), utm(-500, 0));
        assertThat(step(lower, ME, 10, flying(1, ME, 10, 0), farButAvoidingMe)).containsExactly(T0_RISK);
        assertThat(lower.avoidingId()).isEqualTo(2);
    }

    @Test
    void noRiskNoTransition() {
        assertThat(step(lower, ME, 10, flying(1, ME, 10, 0), flying(2, utm(0, 100), 10, 0))).isEmpty();
        assertThat(lower.state()).isEqualTo(NORMAL);
        assertThat(actions.orders).isEmpty();
    }

    @Test
    void t1ADroneBusyWithAThirdMakesMeWait() {
        Beacon thirdMovingAside = Fixtures.beacon(3, MOVING_ASIDE, 2, 10, 0, Fixtures.line(HIGHER_AT, -10, 0, 20));
        assertThat(step(lower, ME, 10, flying(1, ME, 10, 0), thirdMovingAside)).containsExactly(T1_THIRD_DRONE);
        assertThat(lower.state()).isEqualTo(STAND_STILL);
        assertThat(lower.avoidingId()).isEqualTo(3);
        assertThat(actions.orders).containsExactly("stop");
    }

    @Test
    void t2TheAwaitedDroneBackToNormalAndNoRiskLetsMeResume() {
        t1ADroneBusyWithAThirdMakesMeWait();
        after(2);
        Beacon stillBusyInMyWay = holding(3, GO_ON_PLEASE, 2, utm(5, 3)); // within the safe distance
        assertThat(stepStill(lower, ME, stillBusyInMyWay)).isEmpty();
        after(3);
        assertThat(stepStill(lower, ME, stillBusyInMyWay)).as("waited, but it is still busy in my way")
                .containsExactly(T4_STAND_STILL_WAITED);
        after(1);
        assertThat(stepStill(lower, ME, flying(3, utm(60, 30), 0, 10))).containsExactly(T2_OTHERS_GONE);
        assertThat(lower.state()).isEqualTo(NORMAL);
        assertThat(lower.avoidingId()).isEqualTo(-1);
        assertThat(actions.orders).containsExactly("stop", "resume");
    }

    @Test
    void t1TheAwaitedDroneTurningToMeBecomesATwoDroneCase() {
        t1ADroneBusyWithAThirdMakesMeWait();
        after(5);
        Beacon nowAvoidingMe = holding(3, STAND_STILL, 1, HIGHER_AT, utm(-300, 0));
        assertThat(stepStill(lower, ME, nowAvoidingMe)).containsExactly(T4_STAND_STILL_WAITED, T6_MOVE_ASIDE);
    }

    @Test
    void t2BeaconsExpiredLetMeResume() {
        lowerStandsStill();
        after(1);
        assertThat(stepStill(lower, ME)).containsExactly(T2_OTHERS_GONE);
        assertThat(lower.state()).isEqualTo(NORMAL);
        assertThat(lower.eventCount()).isEqualTo(1);
        assertThat(actions.orders).containsExactly("stop", "resume");
    }

    @Test
    void t3StandingStillPastTheDeadlockTimeoutLands() {
        lowerStandsStill();
        Beacon neverReacts = flying(2, utm(60, 0), -10, 0);
        after(119);
        assertThat(stepStill(lower, ME, neverReacts)).containsExactly(T4_STAND_STILL_WAITED);
        after(1);
        assertThat(stepStill(lower, ME, neverReacts)).containsExactly(T3_STAND_STILL_DEADLOCK);
        assertThat(lower.state()).isEqualTo(EMERGENCY_LAND);
        assertThat(actions.orders).containsExactly("stop", "land");
        after(1);
        assertThat(stepStill(lower, ME)).as("emergency land is final").isEmpty();
        assertThat(lower.state()).isEqualTo(EMERGENCY_LAND);
    }

    @Test
    void t4TheStandStillWaitComesBeforeAnyDecision() {
        lowerStandsStill();
        after(4);
        assertThat(stepStill(lower, ME, HIGHER_STILL_ON_MY_LINE)).isEmpty();
        after(1);
        assertThat(stepStill(lower, ME, HIGHER_STILL_ON_MY_LINE)).startsWith(T4_STAND_STILL_WAITED);
    }

    @Test
    void t4TheStandStillWaitCountsFromWhenTheDroneHasStopped() {
        lowerStandsStill();
        after(3);
        Beacon ownBraking = holding(1, STAND_STILL, 2, ME);
        assertThat(step(lower, ME, 2.0, ownBraking, HIGHER_STILL_ON_MY_LINE)).isEmpty(); // still braking at 3 s
        after(4);
        assertThat(stepStill(lower, ME, HIGHER_STILL_ON_MY_LINE)).isEmpty(); // 7 s after the order, 4 s stopped
        after(1);
        assertThat(stepStill(lower, ME, HIGHER_STILL_ON_MY_LINE)).containsExactly(T4_STAND_STILL_WAITED, T6_MOVE_ASIDE);
    }

    @Test
    void t5T6TheLowerDecidesOnlyOnceTheHigherHasStoppedToo() {
        lowerStandsStill();
        after(5);
        Beacon higherStillBraking = beacon(2, STAND_STILL, 1, 3.0, 0,
                List.of(point(utm(100, 50)), point(utm(-300, 50))));
        assertThat(stepStill(lower, ME, higherStillBraking)).containsExactly(T4_STAND_STILL_WAITED);
        after(1);
        Beacon higherStopped = holding(2, STAND_STILL, 1, utm(100, 50), utm(-300, 50));
        assertThat(stepStill(lower, ME, higherStopped)).containsExactly(T5_GO_ON_PLEASE);
    }

    @Test
    void t4TheLowerWaitsUntilTheHigherStandsStillForIt() {
        lowerStandsStill();
        after(5);
        Beacon higherStillNormal = flying(2, utm(60, 0), -10, 0);
        assertThat(stepStill(lower, ME, higherStillNormal)).containsExactly(T4_STAND_STILL_WAITED);
        after(1);
        assertThat(stepStill(lower, ME, higherStillNormal)).isEmpty();
        after(1);
        assertThat(stepStill(lower, ME, HIGHER_STILL_ON_MY_LINE)).containsExactly(T6_MOVE_ASIDE);
    }

    @Test
    void t5NotOnTheHigherDronesRouteSaysGoOnPlease() {
        lowerStandsStill();
        after(5);
        Beacon higherOnAParallelRoute = holding(2, STAND_STILL, 1, utm(100, 50), utm(-300, 50));
        assertThat(stepStill(lower, ME, higherOnAParallelRoute)).containsExactly(T4_STAND_STILL_WAITED, T5_GO_ON_PLEASE);
        assertThat(lower.state()).isEqualTo(GO_ON_PLEASE);
        assertThat(lower.avoidingId()).isEqualTo(2);
        assertThat(actions.orders).containsExactly("stop");
    }

    @Test
    void t6OnTheHigherDronesRouteMovesToTheSafePoint() {
        lowerMovesAside();
        assertThat(lower.state()).isEqualTo(MOVING_ASIDE);
        assertThat(actions.orders).containsExactly("stop", "moveTo");
        UtmPoint target = actions.targets.get(0);
        assertThat(target.eastingM()).isCloseTo(E0, within(1e-6));
        assertThat(target.northingM()).isCloseTo(N0 - 8.0, within(1e-6));
        assertThat(lower.safePoint()).contains(target);
    }

    @Test
    void t6TheHigherDroneNeverMovesAside() {
        assertThat(step(higher, HIGHER_AT, 10, flying(2, HIGHER_AT, -10, 0), flying(1, ME, 10, 0))).containsExactly(T0_RISK);
        after(5);
        Beacon lowerStillOnMyLine = holding(1, STAND_STILL, 2, ME, utm(400, 0));
        assertThat(stepStill(higher, HIGHER_AT, lowerStillOnMyLine)).containsExactly(T4_STAND_STILL_WAITED);
        assertThat(higher.state()).isEqualTo(STAND_STILL);
        assertThat(actions.orders).containsExactly("stop");
    }

    @Test
    void t7MovingAsidePastTheDeadlockTimeoutLands() {
        lowerMovesAside();
        after(119);
        assertThat(step(lower, utm(0, -3), 2, null, HIGHER_STILL_ON_MY_LINE)).isEmpty();
        after(1);
        assertThat(step(lower, utm(0, -3), 2, null, HIGHER_STILL_ON_MY_LINE)).containsExactly(T7_MOVING_ASIDE_DEADLOCK);
        assertThat(lower.state()).isEqualTo(EMERGENCY_LAND);
        assertThat(actions.orders).containsExactly("stop", "moveTo", "land");
    }

    @Test
    void t8TheOtherGoneWhileMovingAsideResumes() {
        lowerMovesAside();
        after(2);
        assertThat(step(lower, utm(0, -3), 2, null)).containsExactly(T8_MOVING_ASIDE_OTHER_GONE);
        assertThat(lower.state()).isEqualTo(NORMAL);
        assertThat(lower.safePoint()).isEmpty();
        assertThat(actions.orders).containsExactly("stop", "moveTo", "resume");
    }

    @Test
    void t9ReachingTheSafePointAndStoppingSaysGoOnPlease() {
        lowerMovesAside();
        after(1);
        assertThat(step(lower, utm(0, -5), 0, null, HIGHER_STILL_ON_MY_LINE)).as("not there yet").isEmpty();
        after(1);
        assertThat(step(lower, SAFE, 2, null, HIGHER_STILL_ON_MY_LINE)).as("there, still moving").isEmpty();
        after(1);
        assertThat(step(lower, utm(0.5, -7.5), 0.1, null, HIGHER_STILL_ON_MY_LINE)).containsExactly(T9_SAFE_POINT_REACHED);
        assertThat(lower.state()).isEqualTo(GO_ON_PLEASE);
        assertThat(lower.safePoint()).isEmpty();
        assertThat(actions.orders).containsExactly("stop", "moveTo");
    }

    @Test
    void t10TheHigherDroneSayingItPassedLetsMeResume() {
        lowerSaysGoOnPlease();
        after(1);
        assertThat(stepStill(lower, SAFE, flying(2, utm(-30, 0), -10, 0)).stream().toList())
                .as("a normal beacon is the passed signal").containsExactly(T10_PASSED);
        assertThat(lower.state()).isEqualTo(NORMAL);
        assertThat(lower.eventCount()).isEqualTo(1);
        assertThat(actions.orders).containsExactly("stop", "moveTo", "resume");
    }

    @Test
    void t10NotBeforeTheHigherDroneStopsAvoidingMe() {
        lowerSaysGoOnPlease();
        after(1);
        Beacon passing = Fixtures.beacon(2, PASSING_BY, 1, 10, 0, Fixtures.line(utm(60, 0), -10, 0, 50));
        assertThat(stepStill(lower, SAFE, passing)).isEmpty();
        after(1);
        assertThat(stepStill(lower, SAFE, flying(2, utm(-20, 0), -10, 0))).containsExactly(T10_PASSED);
    }

    @Test
    void t11YieldingPastTheDeadlockTimeoutLands() {
        lowerSaysGoOnPlease();
        after(119);
        assertThat(stepStill(lower, SAFE, HIGHER_STILL_ON_MY_LINE)).isEmpty();
        after(1);
        assertThat(stepStill(lower, SAFE, HIGHER_STILL_ON_MY_LINE)).containsExactly(T11_GO_ON_PLEASE_DEADLOCK);
        assertThat(lower.state()).isEqualTo(EMERGENCY_LAND);
        assertThat(actions.orders).containsExactly("stop", "moveTo", "land");
    }

    @Test
    void t12TheOtherGoneWhileYieldingResumes() {
        lowerSaysGoOnPlease();
        after(10);
        assertThat(stepStill(lower, SAFE)).containsExactly(T12_GO_ON_PLEASE_OTHER_GONE);
        assertThat(lower.state()).isEqualTo(NORMAL);
        assertThat(actions.orders).containsExactly("stop", "moveTo", "resume");
    }

    @Test
    void t13TheLowerDroneYieldingLetsTheHigherPass() {
        assertThat(step(higher, HIGHER_AT, 10, flying(2, HIGHER_AT, -10, 0), flying(1, ME, 10, 0))).containsExactly(T0_RISK);
        after(2);
        assertThat(stepStill(higher, HIGHER_AT, holding(1, GO_ON_PLEASE, 2, SAFE))).as("still waiting").isEmpty();
        after(3);
        assertThat(stepStill(higher, HIGHER_AT, holding(1, GO_ON_PLEASE, 2, SAFE)))
                .containsExactly(T4_STAND_STILL_WAITED, T13_PASS);
        assertThat(higher.state()).isEqualTo(PASSING_BY);
        assertThat(higher.avoidingId()).isEqualTo(1);
        assertThat(actions.orders).containsExactly("stop", "resume");
    }

    @Test
    void t14OvertakenWhenTheDistanceGrowsThreeStepsInARow() {
        higherPassesBy();
        Beacon yielding = holding(1, GO_ON_PLEASE, 2, SAFE);
        // One step a second flying west at 10 m/s: abreast of drone 1 at 10 s, growing at 11, 12, 13 s.
        for (int k = 1; k <= 12; k++) {
            after(1);
            UtmPoint p = utm(100 - 10 * k, 0);
            assertThat(step(higher, p, 10, flying(2, p, -10, 0), yielding)).as("at %d s", k).isEmpty();
        }
        after(1);
        UtmPoint p = utm(-30, 0);
        assertThat(step(higher, p, 10, flying(2, p, -10, 0), yielding)).containsExactly(T14_OVERTAKEN);
        assertThat(higher.state()).isEqualTo(NORMAL);
        assertThat(higher.eventCount()).isEqualTo(1);
        assertThat(actions.orders).as("already flying its mission").containsExactly("stop", "resume");
    }

    @Test
    void t14NotBeforeTheOvertakingCheckTime() {
        higherPassesBy();
        Beacon behindMe = holding(1, GO_ON_PLEASE, 2, utm(150, 0));
        for (int k = 1; k <= 4; k++) {
            after(1);
            assertThat(step(higher, utm(100 - 10 * k, 0), 10, null, behindMe)).as("at %d s", k).isEmpty();
        }
        after(1);
        assertThat(step(higher, utm(50, 0), 10, null)).as("lost beacons keep its last position")
                .containsExactly(T14_OVERTAKEN);
    }

    @Test
    void t15PassingByPastTheDeadlockTimeoutGoesBackToNormal() {
        higherPassesBy();
        Beacon yielding = holding(1, GO_ON_PLEASE, 2, SAFE);
        after(119);
        assertThat(step(higher, HIGHER_AT, 0, null, yielding)).isEmpty();
        after(1);
        assertThat(step(higher, HIGHER_AT, 0, null, yielding)).containsExactly(T15_PASSING_TIMEOUT);
        assertThat(higher.state()).isEqualTo(NORMAL);
        assertThat(actions.orders).containsExactly("stop", "resume");
    }

    // --- timers and bookkeeping ----------------------------------------------------------------------------

    @Test
    void afterSolvingItIgnoresOnlyTheDroneJustSolvedForTheReListenTime() {
        t10TheHigherDroneSayingItPassedLetsMeResume();
        Beacon staleStillForMe = holding(2, STAND_STILL, 1, utm(-30, 0), utm(-500, 0));
        for (int k = 1; k <= 4; k++) {
            after(1);
            assertThat(step(lower, SAFE, 10, flying(1, SAFE, 10, 0), staleStillForMe)).as("at %d s", k).isEmpty();
        }
        after(1);
        assertThat(step(lower, SAFE, 10, flying(1, SAFE, 10, 0), staleStillForMe)).containsExactly(T0_RISK);
        assertThat(lower.avoidingId()).isEqualTo(2);
    }

    @Test
    void afterSolvingAnyOtherDroneIsHeardAtOnce() {
        t10TheHigherDroneSayingItPassedLetsMeResume();
        after(1);
        Beacon headOn = flying(3, utm(40, -8), -10, 0);
        assertThat(step(lower, SAFE, 10, flying(1, SAFE, 10, 0), flying(2, utm(-40, 0), -10, 0), headOn))
                .as("a new risk, one second after solving").containsExactly(T0_RISK);
        assertThat(lower.avoidingId()).isEqualTo(3);
    }

    @Test
    void afterSolvingTheDroneJustSolvedIsHeardAgainOnceBusyWithAThird() {
        t10TheHigherDroneSayingItPassedLetsMeResume();
        after(1);
        Beacon stoppedForAThirdOnMyWay = holding(2, STAND_STILL, 3, utm(15, -8), utm(-500, 0));
        assertThat(step(lower, SAFE, 10, flying(1, SAFE, 10, 0), stoppedForAThirdOnMyWay))
                .containsExactly(T1_THIRD_DRONE);
    }

    @Test
    void t10NotWhileTheHigherDroneStillThreatensMe() {
        lowerSaysGoOnPlease();
        after(1);
        Beacon stoppedForAThirdNextToMe = holding(2, STAND_STILL, 3, utm(5, -3), utm(-300, 0));
        assertThat(stepStill(lower, SAFE, stoppedForAThirdNextToMe)).as("no longer avoiding me, still there")
                .isEmpty();
        after(1);
        assertThat(stepStill(lower, SAFE, flying(2, utm(40, 0), -10, 0))).as("normal, but not past me yet")
                .isEmpty();
        after(1);
        assertThat(stepStill(lower, SAFE, flying(2, utm(-30, 0), -10, 0))).containsExactly(T10_PASSED);
    }

    @Test
    void aStopThatDidNotTakeEffectLandsAtOnceNotAfterTheDeadlockTimeout() {
        lowerStandsStill();
        after(1);
        assertThat(lower.orderFailed(clock.nanos())).containsExactly(T3_STAND_STILL_DEADLOCK);
        assertThat(lower.state()).isEqualTo(EMERGENCY_LAND);
        assertThat(actions.orders).containsExactly("stop", "land");
    }

    @Test
    void aMoveOrAResumeThatDidNotTakeEffectLandsToo() {
        lowerMovesAside();
        assertThat(lower.orderFailed(clock.nanos())).containsExactly(T7_MOVING_ASIDE_DEADLOCK);
        higherPassesBy();
        assertThat(higher.orderFailed(clock.nanos())).as("no thesis transition from passing by").isEmpty();
        assertThat(higher.state()).isEqualTo(EMERGENCY_LAND);
        assertThat(higher.orderFailed(clock.nanos())).isEmpty();
        assertThat(actions.orders).containsExactly("stop", "moveTo", "land", "stop", "resume", "land");
    }

    // --- more than two drones ------------------------------------------------------------------------------

    @Test
    void passingByARiskWithAThirdDroneStopsForIt() {
        higherPassesBy();
        after(1);
        UtmPoint p = utm(90, 0);
        Beacon thirdCrossing = flying(3, utm(60, 30), 0, -10);
        assertThat(step(higher, p, 10, flying(2, p, -10, 0), holding(1, GO_ON_PLEASE, 2, SAFE), thirdCrossing))
                .containsExactly(T0_RISK);
        assertThat(higher.state()).isEqualTo(STAND_STILL);
        assertThat(higher.avoidingId()).isEqualTo(3);
        assertThat(actions.orders).containsExactly("stop", "resume", "stop");
    }

    @Test
    void passingByADroneHoveringOnMyWayForAThirdStopsAndWaits() {
        higherPassesBy();
        after(1);
        UtmPoint p = utm(90, 0);
        Beacon hoveringForAnother = holding(4, STAND_STILL, 5, utm(60, 2), utm(60, 300));
        assertThat(step(higher, p, 10, flying(2, p, -10, 0), holding(1, GO_ON_PLEASE, 2, SAFE), hoveringForAnother))
                .containsExactly(T1_THIRD_DRONE);
        assertThat(higher.avoidingId()).isEqualTo(4);
    }

    @Test
    void passingByTheDroneIPassIsNoThirdDrone() {
        higherPassesBy();
        after(1);
        UtmPoint p = utm(90, 0);
        assertThat(step(higher, p, 10, flying(2, p, -10, 0), holding(1, GO_ON_PLEASE, 2, SAFE))).isEmpty();
        assertThat(higher.state()).isEqualTo(PASSING_BY);
    }

    @Test
    void waitingForAThirdADroneStoppedForMeBecomesTheDroneIServe() {
        Beacon thirdMovingAside = Fixtures.beacon(3, MOVING_ASIDE, 2, 10, 0, Fixtures.line(HIGHER_AT, -10, 0, 20));
        assertThat(step(lower, ME, 10, flying(1, ME, 10, 0), thirdMovingAside)).containsExactly(T1_THIRD_DRONE);
        after(1);
        Beacon fourthStillForMe = holding(4, STAND_STILL, 1, utm(0, 60), utm(0, -300));
        stepStill(lower, ME, thirdMovingAside, fourthStillForMe);
        assertThat(lower.avoidingId()).as("no cycle: 4 waits for me, so I serve 4").isEqualTo(4);
        after(5);
        // the third has reached its safe point (moving toward my way to mine, it would keep me where I am)
        Beacon thirdYielding = holding(3, GO_ON_PLEASE, 2, HIGHER_AT);
        assertThat(stepStill(lower, ME, thirdYielding, fourthStillForMe))
                .containsExactly(T4_STAND_STILL_WAITED, T6_MOVE_ASIDE);
        assertThat(lower.avoidingId()).isEqualTo(4);
    }

    // --- resuming: the way ahead first (issue 8's resume race) ----------------------------------------------

    /** Where drone 1 would fly from SAFE if it resumed now: east along its route. */
    private static final Beacon RESUMING_EAST = flying(1, SAFE, 10, 0);

    @Test
    void t10NotIntoAThirdDroneHoveringOnTheWayAhead() {
        lowerSaysGoOnPlease();
        after(1);
        Beacon hoveringAheadForAnother = holding(3, STAND_STILL, 4, utm(40, -6), utm(40, 300));
        assertThat(stepStillResuming(lower, SAFE, RESUMING_EAST, flying(2, utm(-30, 0), -10, 0),
                hoveringAheadForAnother)).as("passed, but a drone hovers ahead: stand still for it")
                .containsExactly(T1_THIRD_DRONE);
        assertThat(lower.state()).isEqualTo(STAND_STILL);
        assertThat(lower.avoidingId()).isEqualTo(3);
        assertThat(actions.orders).as("no resume").containsExactly("stop", "moveTo", "stop");
    }

    @Test
    void t10NotIntoADroneAboutToCrossTheWayAhead() {
        lowerSaysGoOnPlease();
        after(1);
        // At 10 m/s I would be at (40, -8) in 4 s; it crosses there then, flying south. It is 48 m from me now.
        Beacon crossingAhead = flying(3, utm(40, 32), 0, -10);
        assertThat(stepStillResuming(lower, SAFE, RESUMING_EAST, flying(2, utm(-30, 0), -10, 0), crossingAhead))
                .containsExactly(T0_RISK);
        assertThat(lower.avoidingId()).isEqualTo(3);
        after(1);
        assertThat(stepStillResuming(lower, SAFE, RESUMING_EAST, flying(2, utm(-40, 0), -10, 0),
                flying(3, utm(40, -60), 0, -10))).as("once it has crossed").isEmpty();
    }

    @Test
    void t10WhenTheWayAheadIsClear() {
        lowerSaysGoOnPlease();
        after(1);
        Beacon hoveringOffMyWay = holding(3, STAND_STILL, 4, utm(40, 60), utm(40, 300));
        assertThat(stepStillResuming(lower, SAFE, RESUMING_EAST, flying(2, utm(-30, 0), -10, 0), hoveringOffMyWay))
                .containsExactly(T10_PASSED);
        assertThat(actions.orders).containsExactly("stop", "moveTo", "resume");
    }

    @Test
    void t12NotIntoAThirdDroneHoveringOnTheWayAhead() {
        lowerSaysGoOnPlease();
        after(10);
        Beacon hoveringAhead = holding(3, STAND_STILL, 4, utm(40, -6), utm(40, 300));
        assertThat(stepStillResuming(lower, SAFE, RESUMING_EAST, hoveringAhead)).containsExactly(T1_THIRD_DRONE);
        assertThat(actions.orders).doesNotContain("resume");
    }

    @Test
    void t13NotIntoAThirdDroneComingHeadOn() {
        assertThat(step(higher, HIGHER_AT, 10, flying(2, HIGHER_AT, -10, 0), flying(1, ME, 10, 0))).containsExactly(T0_RISK);
        after(5);
        Beacon headOn = flying(3, utm(20, 0), 10, 0);
        assertThat(stepStillResuming(higher, HIGHER_AT, flying(2, HIGHER_AT, -10, 0),
                holding(1, GO_ON_PLEASE, 2, SAFE), headOn)).containsExactly(T4_STAND_STILL_WAITED, T0_RISK);
        assertThat(higher.state()).isEqualTo(STAND_STILL);
        assertThat(higher.avoidingId()).isEqualTo(3);
        assertThat(actions.orders).as("still standing: no resume, no new order").containsExactly("stop");
    }

    @Test
    void t13PassesDronesThatAllSayGoOnPleaseToMe() {
        assertThat(step(higher, HIGHER_AT, 10, flying(2, HIGHER_AT, -10, 0), flying(1, ME, 10, 0))).containsExactly(T0_RISK);
        after(5);
        Beacon alsoYieldingToMe = holding(0, GO_ON_PLEASE, 2, utm(50, 8.5));
        assertThat(stepStillResuming(higher, HIGHER_AT, flying(2, HIGHER_AT, -10, 0),
                holding(1, GO_ON_PLEASE, 2, SAFE), alsoYieldingToMe)).containsExactly(T4_STAND_STILL_WAITED, T13_PASS);
    }

    // --- chains of waits ------------------------------------------------------------------------------------

    @Test
    void waitingForAThirdEndsOnceItIsOutOfMyWayThoughStillBusy() {
        t1ADroneBusyWithAThirdMakesMeWait();
        Beacon busyInMyWay = holding(3, STAND_STILL, 2, utm(30, 3), utm(30, 300));
        for (int k = 1; k <= 10; k++) {
            after(1);
            stepStillResuming(lower, ME, flying(1, ME, 10, 0), busyInMyWay);
        }
        assertThat(lower.state()).as("in my way: I wait").isEqualTo(STAND_STILL);
        after(1);
        // It moved aside for drone 2 and waits there; drone 2 waits for others in turn: a chain.
        Beacon busyOffMyWay = holding(3, GO_ON_PLEASE, 2, utm(30, 40));
        assertThat(stepStillResuming(lower, ME, flying(1, ME, 10, 0), busyOffMyWay)).containsExactly(T2_OTHERS_GONE);
        assertThat(actions.orders).containsExactly("stop", "resume");
    }

    @Test
    void aChainOfWaitsLongerThanTheDeadlockTimeoutDoesNotLandADroneWhoseWayIsClear() {
        t1ADroneBusyWithAThirdMakesMeWait();
        Beacon busyFarFromMyWay = holding(3, STAND_STILL, 2, utm(30, 60), utm(30, 300));
        after(5);
        assertThat(stepStillResuming(lower, ME, flying(1, ME, 10, 0), busyFarFromMyWay))
                .containsExactly(T4_STAND_STILL_WAITED, T2_OTHERS_GONE);
        for (int k = 1; k <= 150; k++) {
            after(1);
            step(lower, utm(10 * k, 0), 10, flying(1, utm(10 * k, 0), 10, 0), busyFarFromMyWay);
        }
        assertThat(lower.state()).isNotEqualTo(EMERGENCY_LAND);
    }

    @Test
    void handedOnForEverTheDroneLandsAfterTwiceTheDeadlockTimeoutOutOfNormalFlight() {
        // Drones 3 and 4, each busy with drone 2, take turns in my way every 60 s: every hand-on restarts G_timeout
        // (120 s), so only the bound on one episode out of normal flight (240 s) ends it (a ring of 4 such drones
        // hovered 3 hours in the sweep).
        t1ADroneBusyWithAThirdMakesMeWait();
        List<Transition> fired = List.of();
        for (int k = 1; k <= 4 && fired.isEmpty(); k++) {
            after(60);
            boolean third = k % 2 == 0;
            Beacon b3 = holding(3, STAND_STILL, 2, third ? utm(30, 3) : utm(30, 300), utm(30, 400));
            Beacon b4 = holding(4, STAND_STILL, 2, third ? utm(30, 300) : utm(30, -3), utm(30, 400));
            fired = stepStillResuming(lower, ME, flying(1, ME, 10, 0), b3, b4);
            if (k < 4) {
                assertThat(fired).as("hand-on %d", k).endsWith(T1_THIRD_DRONE);
                fired = List.of();
            }
        }
        assertThat(fired).as("240 s out of normal flight").containsExactly(T3_STAND_STILL_DEADLOCK);
        assertThat(lower.state()).isEqualTo(EMERGENCY_LAND);
    }

    @Test
    void movingAsideAvoidsAThirdDroneHoveringNearTheSafePointAndStopsForOneComingNear() {
        lowerStandsStill();
        after(5);
        // Pushed off the east-west route I would go to SAFE (0, -8): drone 3 hovers 4 m beyond it.
        UtmPoint third = utm(0, -12);
        Beacon hoveringBeyondSafe = holding(3, GO_ON_PLEASE, 4, third);
        assertThat(stepStill(lower, ME, HIGHER_STILL_ON_MY_LINE, hoveringBeyondSafe))
                .containsExactly(T4_STAND_STILL_WAITED, T6_MOVE_ASIDE);
        UtmPoint p = lower.safePoint().orElseThrow();
        assertThat(p.horizontalDistanceM(SAFE)).as("not the pushed point").isGreaterThan(1);
        assertThat(new SafePoint(7.5).isOnRoute(p, List.of(HIGHER_AT, utm(-300, 0)))).isFalse();
        assertThat(new RiskCheck(SwarmSimulation.CONFIG).blocksMove(ME, p, at(hoveringBeyondSafe, clock.nanos())))
                .as("the way there keeps the safe distance from drone 3").isFalse();
        after(1);
        Beacon comingAcross = flying(3, utm(-60, p.northingM() - Fixtures.N0), 10, 0);
        assertThat(step(lower, ME, 2, holding(1, MOVING_ASIDE, 2, ME), HIGHER_STILL_ON_MY_LINE, comingAcross))
                .as("0 from moving aside").containsExactly(T0_RISK);
        assertThat(lower.status()).isEqualTo(new BeaconSource.Status(STAND_STILL, 3));
        assertThat(actions.orders).as("stopped on the way").endsWith("moveTo", "stop");
    }

    @Test
    void yieldingToOneDroneIMoveOffTheRouteOfAnotherHigherDroneStandingStillForMe() {
        lowerSaysGoOnPlease();
        after(1);
        // Drone 3 stands still for me: I am on its north-south route, still yielding to drone 2.
        Beacon thirdWaitsForMe = holding(3, STAND_STILL, 1, utm(0, 60), utm(0, -300));
        Beacon passing = Fixtures.beacon(2, PASSING_BY, 1, 10, 0, Fixtures.line(HIGHER_AT, -10, 0, 50));
        assertThat(stepStill(lower, SAFE, passing, thirdWaitsForMe))
                .as("not while 2 passes by: it does not watch me").isEmpty();
        after(1);
        assertThat(stepStill(lower, SAFE, HIGHER_STILL_ON_MY_LINE, thirdWaitsForMe)).containsExactly(T6_MOVE_ASIDE);
        assertThat(lower.avoidingId()).as("still yielding to 2").isEqualTo(2);
        UtmPoint p = lower.safePoint().orElseThrow();
        assertThat(new SafePoint(7.5).isOnRoute(p, List.of(utm(0, 60), utm(0, -300)))).isFalse();
        assertThat(new SafePoint(7.5).isOnRoute(p, List.of(HIGHER_AT, utm(-300, 0)))).as("nor onto 2's").isFalse();
    }

    @Test
    void handedOnToAnotherDroneWhileStandingStillTheDeadlockTimeoutRestarts() {
        t1ADroneBusyWithAThirdMakesMeWait();
        Beacon busyInMyWay = holding(3, STAND_STILL, 2, utm(30, 3), utm(30, 300));
        after(100);
        stepStillResuming(lower, ME, flying(1, ME, 10, 0), busyInMyWay);
        after(1);
        Beacon fourthStillForMe = holding(4, STAND_STILL, 1, utm(0, 60), utm(0, -300));
        assertThat(stepStillResuming(lower, ME, flying(1, ME, 10, 0), busyInMyWay, fourthStillForMe))
                .containsExactly(T0_RISK);
        after(30);
        assertThat(stepStillResuming(lower, ME, flying(1, ME, 10, 0), busyInMyWay, fourthStillForMe))
                .as("131 s after the stop, 30 s after the hand-on").containsExactly(T4_STAND_STILL_WAITED, T6_MOVE_ASIDE);
    }

    @Test
    void t13NotOnAGoOnPleaseWithoutPoints() {
        assertThat(step(higher, HIGHER_AT, 10, flying(2, HIGHER_AT, -10, 0), flying(1, ME, 10, 0))).containsExactly(T0_RISK);
        after(5);
        assertThat(stepStill(higher, HIGHER_AT, beacon(1, GO_ON_PLEASE, 2, 0, 0, List.of())))
                .as("no position to pass: wait for the next beacon").containsExactly(T4_STAND_STILL_WAITED);
        after(1);
        assertThat(stepStill(higher, HIGHER_AT, holding(1, GO_ON_PLEASE, 2, SAFE))).containsExactly(T13_PASS);
    }

    @Test
    void theLowerYieldsToAHigherDroneStoppedForAThirdToo() {
        lowerStandsStill();
        after(5);
        // 60 m ahead: a hovering drone is in my way once my path within the maximum distance comes near it
        Beacon higherStillForAThird = holding(2, STAND_STILL, 3, utm(60, 0), utm(-300, 0));
        assertThat(stepStillResuming(lower, ME, flying(1, ME, 10, 0), higherStillForAThird))
                .as("it hovers on my way").containsExactly(T4_STAND_STILL_WAITED, T6_MOVE_ASIDE);
        assertThat(lower.avoidingId()).isEqualTo(2);
    }

    @Test
    void aBeaconWithoutPointsNeverThrowsInAnyState() {
        Beacon empty = beacon(2, GO_ON_PLEASE, 1, 0, 0, List.of());
        higherPassesBy();
        for (CollisionDetector d : List.of(lower, higher)) {
            for (int k = 0; k < 8; k++) {
                after(1);
                stepStill(d, ME, beacon(1, GO_ON_PLEASE, 2, 0, 0, List.of()), empty,
                        beacon(3, NORMAL, -1, 5, 0, List.of()), beacon(4, STAND_STILL, 1, 0, 0, List.of()));
            }
        }
        assertThat(higher.state()).isIn(NORMAL, STAND_STILL, PASSING_BY);
    }

    @Test
    void timeInEachStateIsAccumulated() {
        step(lower, ME, 10, flying(1, ME, 10, 0));
        after(7);
        lowerStandsStill();
        after(5);
        stepStill(lower, ME, holding(2, STAND_STILL, 1, utm(100, 50), utm(-300, 50)));
        after(3);
        stepStill(lower, ME, holding(2, STAND_STILL, 1, utm(100, 50), utm(-300, 50)));
        assertThat(lower.stateTimesNanos())
                .containsEntry(NORMAL, 7 * S)
                .containsEntry(STAND_STILL, 5 * S)
                .containsEntry(GO_ON_PLEASE, 3 * S)
                .containsEntry(MOVING_ASIDE, 0L);
    }

    @Test
    void noSafePointKeepsStandingStill() {
        lowerStandsStill();
        after(5);
        // Its route zigzags 10 m apart over 200 x 100 m around me (a survey): nowhere within the search (40 m) is
        // 7.5 m from every leg.
        List<UtmPoint> legs = new java.util.ArrayList<>(List.of(HIGHER_AT));
        for (int k = -5; k <= 5; k++) {
            legs.add(utm(k % 2 == 0 ? 100 : -100, 10 * k));
            legs.add(utm(k % 2 == 0 ? -100 : 100, 10 * k));
        }
        Beacon survey = holding(2, STAND_STILL, 1, legs.toArray(UtmPoint[]::new));
        assertThat(stepStill(lower, ME, survey)).containsExactly(T4_STAND_STILL_WAITED);
        assertThat(lower.state()).isEqualTo(STAND_STILL);
        assertThat(lower.safePoint()).isEmpty();
    }
}
