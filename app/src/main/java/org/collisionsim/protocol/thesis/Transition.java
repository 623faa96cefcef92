package org.collisionsim.protocol.thesis;

import static org.collisionsim.protocol.thesis.ProtocolState.EMERGENCY_LAND;
import static org.collisionsim.protocol.thesis.ProtocolState.GO_ON_PLEASE;
import static org.collisionsim.protocol.thesis.ProtocolState.MOVING_ASIDE;
import static org.collisionsim.protocol.thesis.ProtocolState.NORMAL;
import static org.collisionsim.protocol.thesis.ProtocolState.PASSING_BY;
import static org.collisionsim.protocol.thesis.ProtocolState.STAND_STILL;

/** The transitions of the protocol state machine, numbered as in the thesis (figure 21) and SPEC §8. */
public enum Transition {
    T0_RISK(0, NORMAL, STAND_STILL, "risk found, or a beacon says its sender is avoiding me: stop"),
    T1_THIRD_DRONE(1, NORMAL, STAND_STILL, "a drone I may collide with is avoiding a third one: stop and wait"),
    T2_OTHERS_GONE(2, STAND_STILL, NORMAL, "the awaited drone is gone or back to normal without risk: resume"),
    T3_STAND_STILL_DEADLOCK(3, STAND_STILL, EMERGENCY_LAND, "standing still too long, other still there: land"),
    T4_STAND_STILL_WAITED(4, STAND_STILL, STAND_STILL, "the stand-still wait is over: decide"),
    T5_GO_ON_PLEASE(5, STAND_STILL, GO_ON_PLEASE, "lower id, not on the other's route: let it pass"),
    T6_MOVE_ASIDE(6, STAND_STILL, MOVING_ASIDE, "lower id, on the other's route: move to the safe point"),
    T7_MOVING_ASIDE_DEADLOCK(7, MOVING_ASIDE, EMERGENCY_LAND, "moving aside too long, other still there: land"),
    T8_MOVING_ASIDE_OTHER_GONE(8, MOVING_ASIDE, NORMAL, "the other drone is gone: resume"),
    T9_SAFE_POINT_REACHED(9, MOVING_ASIDE, GO_ON_PLEASE, "safe point reached: let it pass"),
    T10_PASSED(10, GO_ON_PLEASE, NORMAL, "the higher drone's beacon says it has passed me: resume"),
    T11_GO_ON_PLEASE_DEADLOCK(11, GO_ON_PLEASE, EMERGENCY_LAND, "yielding too long, other still there: land"),
    T12_GO_ON_PLEASE_OTHER_GONE(12, GO_ON_PLEASE, NORMAL, "the other drone is gone: resume"),
    T13_PASS(13, STAND_STILL, PASSING_BY, "higher id, the lower one says go on please: resume and pass"),
    T14_OVERTAKEN(14, PASSING_BY, NORMAL, "distance to the stopped drone grows: it is behind"),
    T15_PASSING_TIMEOUT(15, PASSING_BY, NORMAL, "passing too long: give up, keep flying (the lower lands)");

    private final int number;
    private final ProtocolState from;
    private final ProtocolState to;
    private final String meaning;

    Transition(int number, ProtocolState from, ProtocolState to, String meaning) {
        this.number = number;
        this.from = from;
        this.to = to;
        this.meaning = meaning;
    }

    /** The thesis' number for this transition. */
    public int number() {
        return number;
    }

    public ProtocolState from() {
        return from;
    }

    public ProtocolState to() {
        return to;
    }

    public String meaning() {
        return meaning;
    }
}
