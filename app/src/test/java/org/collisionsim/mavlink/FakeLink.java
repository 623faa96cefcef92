package org.collisionsim.mavlink;

import java.util.ArrayList;
import java.util.List;
import org.collisionsim.clock.ManualClock;

/** A drone link that records what orders send. */
final class FakeLink implements DroneLink {

    final ManualClock clock;
    final List<Object> sent = new ArrayList<>();
    boolean missionInt = true;
    boolean setModeMessage;

    FakeLink(ManualClock clock) {
        this.clock = clock;
    }

    @Override
    public void send(Object payload) {
        sent.add(payload);
    }

    @Override
    public int targetSystem() {
        return 1;
    }

    @Override
    public int targetComponent() {
        return 1;
    }

    @Override
    public long nanos() {
        return clock.nanos();
    }

    @Override
    public boolean missionIntPreferred() {
        return missionInt;
    }

    @Override
    public void missionIntPreferred(boolean preferred) {
        missionInt = preferred;
    }

    @Override
    public boolean setModeMessagePreferred() {
        return setModeMessage;
    }

    @Override
    public void setModeMessagePreferred(boolean preferred) {
        setModeMessage = preferred;
    }

    <T> List<T> sentOf(Class<T> type) {
        return sent.stream().filter(type::isInstance).map(type::cast).toList();
    }

    Object last() {
        return sent.get(sent.size() - 1);
    }
}
