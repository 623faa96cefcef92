package org.collisionsim.protocol.thesis;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.EnumMap;
import java.util.List;
import java.util.Optional;
import java.util.function.IntPredicate;
import org.collisionsim.protocol.thesis.Beacon.BeaconPoint;
import org.collisionsim.api.UtmPoint;

/**
 * One drone's collision avoidance protocol (SPEC §8, thesis §8.3 and figure 21): the six states and the
 * transitions 0–15. Pure logic: the driver calls {@link #step} every risk-check period with the newest beacons
 * and the current time; orders go out through {@link AvoidanceActions}. A higher drone id has right of way: the
 * lower one moves aside or says go on please, the higher one stands still, then passes by.
 * <p>
 * In normal flight each step looks, in id order, for a beacon saying its sender avoids me (transition 0), then
 * runs the risk check against every neighbour (0, or 1 if that neighbour is busy with a third drone). For the
 * re-listen time after leaving the protocol it ignores only the drone it just solved with (its stale "avoiding
 * you" beacons, its risk while it flies away), unless that drone is now busy with a third; every other drone is
 * heard at once. Every other state serves one drone, {@link #avoidingId()}, and keeps watching the rest
 * (docs/protocol.md, "More than two drones"): passing by, a risk with any third drone stops it (0 or 1); waiting
 * for a third, a beacon of another drone saying it avoids me turns the wait into a two-drone case with it.
 * <p>
 * No resume without a look ahead: before every resume (2, 8, 10, 12, 13) the path the drone would fly is checked
 * against the newest beacon of every drone heard; a drone in the way keeps it hovering, serving that drone. A wait
 * for a drone that does not wait for me (normal, or busy with a third) ends as soon as the way is clear, so a
 * wait never hangs on the drones beyond the one in the way (chains of waits). A move aside clears the routes of every
 * higher drone standing still for me, and its way there is checked against every other drone before and during it.
 * The deadlock timeout (G_timeout) counts from entering the current state; one episode out of normal flight is
 * bounded by G_timeout per drone heard (at least twice G_timeout), however often the state or the drone served
 * changed.
 * <p>
 * Thread-safe: the driver steps it while the beaconing thread reads its state.
 */
public final class CollisionDetector {

    /** Moving aside ends when the drone is this close to the safe point... */
    public static final double ARRIVAL_RADIUS_M = 2.0;
    /** ...and slower than this. */
    public static final double ARRIVAL_SPEED_MPS = 0.5;
    /** Consecutive growing distances that prove the overtaking is done. */
    public static final int OVERTAKE_GROWING_SAMPLES = 3;

    private final int myId;
    private final AvoidanceActions actions;
    private final RiskCheck riskCheck;
    private final SafePoint safePointFinder;
    private final OvertakeTracker overtake = new OvertakeTracker(OVERTAKE_GROWING_SAMPLES);
    private final long standStillWaitNanos;
    private final long overtakeCheckNanos;
    private final long relistenNanos;
    private final long deadlockNanos;

    private final EnumMap<ProtocolState, Long> stateTimes = new EnumMap<>(ProtocolState.class);
    private ProtocolState state = ProtocolState.NORMAL;
    private int avoidingId = -1;
    private int eventCount;
    private UtmPoint safePoint;
    private long enteredNanos;
    private long lastStepNanos;
    private boolean stepped;
    private boolean waitDone;
    /** In STAND_STILL: the stop order, or the last step that saw this drone still moving. */
    private long lastMovingNanos;
    private boolean waitingForThird;
    private long deafUntilNanos = Long.MIN_VALUE;
    /** The drone last solved with: the only one ignored until deafUntilNanos. */
    private int solvedId = -1;
    private UtmPoint stoppedDrone;
    /** When the drone last left normal flight: the start of the episode {@link #timedOut} bounds. */
    private long leftNormalNanos;
    /** The most drones heard at once since leaving normal flight: each may hold me for one encounter. */
    private int episodeDrones;
    /** In GO_ON_PLEASE: the drone I yield to was seen busy with another since it last avoided me. */
    private boolean servedTurnedAway;

    public CollisionDetector(int myId, ProtocolConfig config, AvoidanceActions actions) {
        this(myId, config, actions, new RiskCheck(config), new SafePoint(config.safeDistanceM()));
    }

    /** With its own risk check and safe-point finder (MBCAP's speed-dependent distance, smoothed corners). */
    public CollisionDetector(int myId, ProtocolConfig config, AvoidanceActions actions, RiskCheck riskCheck,
                             SafePoint safePointFinder) {
        this.myId = myId;
        this.actions = actions;
        this.riskCheck = riskCheck;
        this.safePointFinder = safePointFinder;
        this.standStillWaitNanos = config.standStillWait().toNanos();
        this.overtakeCheckNanos = config.overtakeCheck().toNanos();
        this.relistenNanos = config.relistenAfterSolving().toNanos();
        this.deadlockNanos = config.deadlockTimeout().toNanos();
        for (ProtocolState s : ProtocolState.values()) {
            stateTimes.put(s, 0L);
        }
    }

    /**
     * Runs the protocol once at the given time and returns the transitions taken, in order (usually none;
     * transition 4 is followed by the decision it allows in the same step).
     */
    public synchronized List<Transition> step(long nowNanos, DetectorInput in) {
        if (stepped) {
            stateTimes.merge(state, Math.max(0, nowNanos - lastStepNanos), Long::sum);
        } else {
            enteredNanos = nowNanos;
        }
        stepped = true;
        lastStepNanos = nowNanos;
        if (state != ProtocolState.NORMAL) {
            episodeDrones = Math.max(episodeDrones, in.neighbours().size());
        }
        List<Transition> fired = new ArrayList<>(2);
        switch (state) {
            case NORMAL -> normal(nowNanos, in, fired);
            case STAND_STILL -> standStill(nowNanos, in, fired);
            case MOVING_ASIDE -> movingAside(nowNanos, in, fired);
            case GO_ON_PLEASE -> goOnPlease(nowNanos, in, fired);
            case PASSING_BY -> passingBy(nowNanos, in, fired);
            case EMERGENCY_LAND -> { }
        }
        return fired;
    }

    private void normal(long now, DetectorInput in, List<Transition> fired) {
        int[] ids = heard(in, -1);
        for (int id : ids) {
            Beacon b = in.neighbours().get(id).beacon();
            if (isAvoidingMe(b) && !isJustSolved(now, id, b)) {
                enterStandStill(now, id, false, Transition.T0_RISK, fired);
                return;
            }
        }
        stopForRisk(now, in, ids, fired);
    }

    /** The drones heard, but me and {@code except}, in id order. */
    private int[] heard(DetectorInput in, int except) {
        int[] ids = in.neighbours().keySet().stream().mapToInt(Integer::intValue)
                .filter(id -> id != myId && id != except).toArray();
        Arrays.sort(ids);
        return ids;
    }

    /**
     * Whether the re-listen time ignores this drone: the one just solved with, unless it is busy with a third
     * now (then it is a new encounter, and ignoring it could fly me into it).
     */
    private boolean isJustSolved(long now, int id, Beacon b) {
        return id == solvedId && now < deafUntilNanos && !isBusyWithThird(b);
    }

    /** Transition 0, or 1 when the drone at risk is busy with a third, for the first drone at risk (id order). */
    private boolean stopForRisk(long now, DetectorInput in, int[] ids, List<Transition> fired) {
        int id = firstAtRisk(in, in.own(), ids, other -> isJustSolved(now, other, in.neighbours().get(other).beacon()));
        if (id < 0) {
            return false;
        }
        boolean third = isBusyWithThird(in.neighbours().get(id).beacon());
        enterStandStill(now, id, third, third ? Transition.T1_THIRD_DRONE : Transition.T0_RISK, fired);
        return true;
    }

    /** The first of {@code ids} (id order), but the skipped ones, whose newest beacon has a risk with my path. */
    private int firstAtRisk(DetectorInput in, TimedBeacon path, int[] ids, IntPredicate skip) {
        if (path == null) {
            return -1;
        }
        for (int id : ids) {
            if (!skip.test(id) && riskCheck.hasRisk(path, in.neighbours().get(id), in.position())) {
                return id;
            }
        }
        return -1;
    }

    /**
     * The drone in my way if I resumed my mission now (docs/protocol.md, "Resuming"): the first, in id order, whose
     * newest beacon has a risk with the path I would fly, or -1 when the way is clear. Every drone heard is
     * checked, the one just dealt with included, but {@code except} and the drones saying go on please to me: those
     * made room for my route (the safe distance), passing them is what they wait for.
     */
    private int inTheWay(DetectorInput in, int except) {
        TimedBeacon path = in.resumePath() != null ? in.resumePath() : in.own();
        return firstAtRisk(in, path, heard(in, except), id -> yieldsToMe(in.neighbours().get(id).beacon()));
    }

    /**
     * Holds the drone where it is, serving {@code id}, the drone in its way, instead of resuming: transition 0, or
     * 1 if that drone is busy with a third, taken from the current state (the log names it). Already standing
     * still, no order is needed. G_timeout restarts, as on any entry through 0 or 1: it bounds one encounter; counted
     * from the first stop, a drone handed on from one drone to the next landed though each encounter progressed.
     */
    private void serve(long now, DetectorInput in, int id, List<Transition> fired) {
        boolean third = isBusyWithThird(in.neighbours().get(id).beacon());
        Transition t = third ? Transition.T1_THIRD_DRONE : Transition.T0_RISK;
        if (state != ProtocolState.STAND_STILL) {
            enterStandStill(now, id, third, t, fired);
            return;
        }
        avoidingId = id;
        waitingForThird = third;
        waitDone = false;
        lastMovingNanos = now;
        enteredNanos = now;
        fired.add(t);
    }

    /**
     * Returns to normal flight through {@code t} if the way ahead is clear; else stays, or serves the drone in the
     * way if it is another one. Returns whether the drone resumed.
     */
    private boolean resumeIfClear(long now, DetectorInput in, Transition t, List<Transition> fired) {
        int blocker = inTheWay(in, -1);
        if (blocker < 0) {
            backToNormal(now, t, fired);
            return true;
        }
        if (blocker != avoidingId) {
            serve(now, in, blocker, fired);
        }
        return false;
    }

    private void enterStandStill(long now, int otherId, boolean third, Transition t, List<Transition> fired) {
        if (state == ProtocolState.NORMAL) {
            leftNormalNanos = now;
            episodeDrones = 0;
        }
        avoidingId = otherId;
        waitingForThird = third;
        waitDone = false;
        lastMovingNanos = now;
        enter(now, t, fired);
        actions.stop();
    }

    private void standStill(long now, DetectorInput in, List<Transition> fired) {
        TimedBeacon other = in.neighbours().get(avoidingId);
        if (other == null) {
            resumeIfClear(now, in, Transition.T2_OTHERS_GONE, fired);
            return;
        }
        if (timedOut(now)) {
            land(now, Transition.T3_STAND_STILL_DEADLOCK, fired);
            return;
        }
        Beacon b = other.beacon();
        if (waitingForThird && !isAvoidingMe(b)) {
            // Another drone standing still or yielding for me would wait for me for ever (a wait cycle): the
            // lowest such id becomes the drone I serve, an ordinary two-drone case ordered by id.
            for (int id : heard(in, avoidingId)) {
                if (isAvoidingMe(in.neighbours().get(id).beacon())) {
                    serve(now, in, id, fired);
                    return;
                }
            }
        }
        if (waitingForThird && isAvoidingMe(b)) {
            waitingForThird = false; // the drone I waited for turns to me: an ordinary two-drone case now
        }
        if (!waitDone) {
            // The wait counts from when the drone has stopped, not from the order (thesis §8: "una vez se ha
            // detenido el dron se espera un tiempo"): deciding while still braking toward the other's route
            // would let it pass closer than the safe distance.
            if (in.speedMps() >= ARRIVAL_SPEED_MPS) {
                lastMovingNanos = now;
                return;
            }
            if (now - lastMovingNanos < standStillWaitNanos) {
                return;
            }
            waitDone = true;
            fired.add(Transition.T4_STAND_STILL_WAITED);
        }
        if (!isAvoidingMe(b)) {
            // It does not wait for me (normal flight, or busy with a third): I resume once my way is clear, whatever
            // it or the drones beyond it are still doing. A wait that hung on a whole chain of drones could outlast
            // G_timeout, or close a cycle (it waits for a drone that waits for me).
            int blocker = inTheWay(in, -1);
            if (blocker < 0) {
                backToNormal(now, Transition.T2_OTHERS_GONE, fired);
                return;
            }
            if (blocker != avoidingId) {
                serve(now, in, blocker, fired);
                return;
            }
            if (waitingForThird) {
                return; // busy with a third, in my way: wait for it (thesis, 1 and 4)
            }
            // Stopped for a third in my way: the lower one decides below (5, 6), the higher one waits.
        }
        if (b.points().isEmpty()) {
            return; // a beacon without points tells neither its route nor where it stands: wait for the next
        }
        if (myId < avoidingId) {
            // Its route is known once it has stopped too: a beacon of a drone still braking starts behind it.
            // Stopped for me or for a third drone alike: waiting until it stops for me could wait for ever
            // when it is held by others (a chain of waits among four drones).
            if (b.state() == ProtocolState.STAND_STILL && b.speedMps() < ARRIVAL_SPEED_MPS) {
                List<List<UtmPoint>> routes = routesToClear(in);
                if (!safePointFinder.isOnAnyRoute(in.position(), routes)) {
                    enter(now, Transition.T5_GO_ON_PLEASE, fired);
                } else {
                    moveAside(now, in, routes, fired);
                }
            }
        } else if (b.state() == ProtocolState.GO_ON_PLEASE && isAvoidingMe(b)) {
            int blocker = inTheWay(in, avoidingId);
            if (blocker >= 0) {
                serve(now, in, blocker, fired); // a third drone on my way: passing would fly into it
                return;
            }
            stoppedDrone = toUtm(b.points().get(0), in.position());
            overtake.reset();
            enter(now, Transition.T13_PASS, fired);
            actions.resume();
        }
    }

    /**
     * The higher drones whose remaining routes I must stand clear of: the one I serve, if it holds still (its route
     * then is the rest of its waypoints) or passes by (its predicted positions), and every other higher drone
     * standing still for me, stopped, since I am in its way.
     */
    private List<List<UtmPoint>> routesToClear(DetectorInput in) {
        List<List<UtmPoint>> routes = new ArrayList<>();
        TimedBeacon served = in.neighbours().get(avoidingId);
        if (served != null && avoidingId > myId && !served.beacon().points().isEmpty()) {
            routes.add(toUtm(served.beacon().points(), in.position()));
        }
        for (int id : heard(in, avoidingId)) {
            Beacon b = in.neighbours().get(id).beacon();
            if (waitsForMeToMove(id, b)) {
                routes.add(toUtm(b.points(), in.position()));
            }
        }
        return routes;
    }

    /** A higher drone standing still for me, stopped: it waits for me to get off its route (6 or 5). */
    private boolean waitsForMeToMove(int id, Beacon b) {
        return id > myId && b.state() == ProtocolState.STAND_STILL && b.avoidingId() == myId
                && b.speedMps() < ARRIVAL_SPEED_MPS && !b.points().isEmpty();
    }

    /**
     * Transition 6 (also from go on please): to a point clear of every route at once whose way there is clear of every
     * other drone, if there is one within the search; else it stays and looks again next step (the deadlock timeout
     * bounds it).
     */
    private void moveAside(long now, DetectorInput in, List<List<UtmPoint>> routes, List<Transition> fired) {
        safePointFinder.findClearOfAll(in.position(), routes, p -> moveBlocker(in, p) < 0).ifPresent(p -> {
            safePoint = p;
            enter(now, Transition.T6_MOVE_ASIDE, fired);
            actions.moveTo(p);
        });
    }

    /**
     * The first drone (id order) near my way from here to {@code target}, but those whose routes I am leaving: a
     * drone moving aside for one drone flew into a third hovering next to its safe point (sweep-d8-s032, 4.7 m).
     */
    private int moveBlocker(DetectorInput in, UtmPoint target) {
        for (int id : heard(in, avoidingId)) {
            Beacon b = in.neighbours().get(id).beacon();
            if (!waitsForMeToMove(id, b) && riskCheck.blocksMove(in.position(), target, in.neighbours().get(id))) {
                return id;
            }
        }
        return -1;
    }

    private void movingAside(long now, DetectorInput in, List<Transition> fired) {
        if (!in.neighbours().containsKey(avoidingId)) {
            resumeIfClear(now, in, Transition.T8_MOVING_ASIDE_OTHER_GONE, fired);
            return;
        }
        if (in.position().horizontalDistanceM(safePoint) <= ARRIVAL_RADIUS_M && in.speedMps() < ARRIVAL_SPEED_MPS) {
            enter(now, Transition.T9_SAFE_POINT_REACHED, fired);
            return;
        }
        int blocker = moveBlocker(in, safePoint);
        if (blocker >= 0) {
            // A drone came near my way to the safe point: stop for it (0, or 1 if it is busy with a third).
            serve(now, in, blocker, fired);
        } else if (timedOut(now)) {
            land(now, Transition.T7_MOVING_ASIDE_DEADLOCK, fired);
        }
    }

    private void goOnPlease(long now, DetectorInput in, List<Transition> fired) {
        TimedBeacon other = in.neighbours().get(avoidingId);
        if (other == null) {
            resumeIfClear(now, in, Transition.T12_GO_ON_PLEASE_OTHER_GONE, fired);
            return;
        }
        boolean avoidingMe = isAvoidingMe(other.beacon());
        if (!avoidingMe) {
            servedTurnedAway = true;
        } else if (servedTurnedAway) {
            // It turned to a third drone, then back to me: a new encounter with it, so G_timeout restarts, as when a
            // standing drone is handed on. A drone yielding to one passing in stages (stopped by a third each time)
            // landed after 120 s though every stage progressed.
            servedTurnedAway = false;
            enteredNanos = now;
        }
        // It was standing still or passing for me when I started yielding: no longer avoiding me = passed; unless
        // it is still in my way (it stopped for a third drone next to me, then flies on).
        if (!avoidingMe && resumeIfClear(now, in, Transition.T10_PASSED, fired)) {
            return;
        }
        if (state == ProtocolState.GO_ON_PLEASE && other.beacon().state() == ProtocolState.STAND_STILL
                && otherWaitsForMeToMove(in)) {
            // Clear of the route of the drone I yield to, I may still stand on the route of another higher drone that
            // stands still for me: move off every such route at once, still yielding to the same drone (6, then 9).
            // Not while the drone I yield to passes by: it does not watch me, and my way could cross its path (3 such
            // moves collided in the sweep).
            List<List<UtmPoint>> routes = routesToClear(in);
            if (safePointFinder.isOnAnyRoute(in.position(), routes)) {
                moveAside(now, in, routes, fired);
                if (state == ProtocolState.MOVING_ASIDE) {
                    return;
                }
            }
        }
        if (state == ProtocolState.GO_ON_PLEASE && timedOut(now)) {
            land(now, Transition.T11_GO_ON_PLEASE_DEADLOCK, fired);
        }
    }

    private boolean otherWaitsForMeToMove(DetectorInput in) {
        for (int id : heard(in, avoidingId)) {
            if (waitsForMeToMove(id, in.neighbours().get(id).beacon())) {
                return true;
            }
        }
        return false;
    }

    private void passingBy(long now, DetectorInput in, List<Transition> fired) {
        TimedBeacon other = in.neighbours().get(avoidingId);
        if (other != null && !other.beacon().points().isEmpty()) {
            stoppedDrone = toUtm(other.beacon().points().get(0), in.position());
        }
        // A lost beacon leaves the last known position: the stopped drone is not moving.
        overtake.observe(in.position(), stoppedDrone);
        int[] others = Arrays.stream(heard(in, avoidingId))
                .filter(id -> !yieldsToMe(in.neighbours().get(id).beacon())).toArray();
        if (stopForRisk(now, in, others, fired)) {
            // A third drone in my way: stop for it (it has right of way, or it stands still where I would pass);
            // the drone I was passing holds on while I threaten it.
            return;
        }
        if (now - enteredNanos >= overtakeCheckNanos && overtake.hasPassed()) {
            backToNormal(now, Transition.T14_OVERTAKEN, fired);
        } else if (now - enteredNanos >= deadlockNanos) {
            backToNormal(now, Transition.T15_PASSING_TIMEOUT, fired);
        }
    }

    /**
     * G_timeout spent in this state (or serving this drone), or the episode's bound spent out of normal flight:
     * G_timeout for each drone heard (each may hold me for one encounter, G_timeout bounding one), at least twice.
     * Without it, rings of hovering drones handing each other on, each hand-on restarting G_timeout, hovered for ever:
     * 3 hours in 9 of the 504 runs of the sweep, until the test's timeout. Twice G_timeout for everyone landed the
     * lowest drones of 8-drone swarms, which yield to each of the others in turn.
     */
    private boolean timedOut(long now) {
        return now - enteredNanos >= deadlockNanos
                || now - leftNormalNanos >= Math.max(2, episodeDrones) * deadlockNanos;
    }

    private void backToNormal(long now, Transition t, List<Transition> fired) {
        enter(now, t, fired);
        solvedId = avoidingId;
        avoidingId = -1;
        eventCount++;
        deafUntilNanos = now + relistenNanos;
        // The higher drone is already flying its mission when it leaves passing by.
        if (t != Transition.T14_OVERTAKEN && t != Transition.T15_PASSING_TIMEOUT) {
            actions.resume();
        }
    }

    /**
     * An order of mine did not take effect, even after its retries: the deadlock's landing, brought forward (a
     * drone that cannot be stopped, moved or resumed must not hover or fly on while its beacons say otherwise).
     * Returns the deadlock transition of the state, or none from normal flight or passing by (the thesis has no
     * landing there; the state still becomes {@link ProtocolState#EMERGENCY_LAND}).
     */
    public synchronized List<Transition> orderFailed(long nowNanos) {
        List<Transition> fired = new ArrayList<>(1);
        switch (state) {
            case STAND_STILL -> land(nowNanos, Transition.T3_STAND_STILL_DEADLOCK, fired);
            case MOVING_ASIDE -> land(nowNanos, Transition.T7_MOVING_ASIDE_DEADLOCK, fired);
            case GO_ON_PLEASE -> land(nowNanos, Transition.T11_GO_ON_PLEASE_DEADLOCK, fired);
            case NORMAL, PASSING_BY -> {
                state = ProtocolState.EMERGENCY_LAND;
                enteredNanos = nowNanos;
                actions.land();
            }
            case EMERGENCY_LAND -> { }
        }
        return fired;
    }

    private void land(long now, Transition t, List<Transition> fired) {
        enter(now, t, fired);
        actions.land();
    }

    private void enter(long now, Transition t, List<Transition> fired) {
        state = t.to();
        enteredNanos = now;
        servedTurnedAway = false;
        if (state != ProtocolState.MOVING_ASIDE) {
            safePoint = null;
        }
        fired.add(t);
    }

    private boolean isAvoidingMe(Beacon b) {
        return b.avoidingId() == myId && isInProtocol(b.state());
    }

    /** It says go on please to me: it stands clear of my route, waiting for me to pass. */
    private boolean yieldsToMe(Beacon b) {
        return b.state() == ProtocolState.GO_ON_PLEASE && b.avoidingId() == myId;
    }

    private boolean isBusyWithThird(Beacon b) {
        return isInProtocol(b.state()) && b.avoidingId() >= 0 && b.avoidingId() != myId;
    }

    private static boolean isInProtocol(ProtocolState s) {
        return s != ProtocolState.NORMAL && s != ProtocolState.EMERGENCY_LAND;
    }

    private static List<UtmPoint> toUtm(List<BeaconPoint> points, UtmPoint frame) {
        List<UtmPoint> out = new ArrayList<>(points.size());
        for (BeaconPoint p : points) {
            out.add(toUtm(p, frame));
        }
        return out;
    }

    private static UtmPoint toUtm(BeaconPoint p, UtmPoint frame) {
        return new UtmPoint(p.x(), p.y(), p.z(), frame.zone(), frame.south());
    }

    public int droneId() {
        return myId;
    }

    public synchronized ProtocolState state() {
        return state;
    }

    /** State and avoided drone of one moment, for a beacon. */
    public synchronized BeaconSource.Status status() {
        return new BeaconSource.Status(state, avoidingId);
    }

    /** The drone this one is avoiding, or -1 in normal flight. */
    public synchronized int avoidingId() {
        return avoidingId;
    }

    /** Risks solved so far: every return to normal flight from the protocol (2, 8, 10, 12, 14, 15). */
    public synchronized int eventCount() {
        return eventCount;
    }

    /** The point this drone is moving to, while moving aside. */
    public synchronized Optional<UtmPoint> safePoint() {
        return Optional.ofNullable(safePoint);
    }

    /** Simulated time spent in each state, up to the last step. */
    public synchronized EnumMap<ProtocolState, Long> stateTimesNanos() {
        return new EnumMap<>(stateTimes);
    }
}
