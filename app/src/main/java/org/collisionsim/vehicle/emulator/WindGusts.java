package org.collisionsim.vehicle.emulator;

import java.util.SplittableRandom;
import org.collisionsim.vehicle.Wind;

/**
 * What the wind does to a flying copter in this model: ArduCopter's position controller flies ground-referenced
 * and its integrator takes up a steady wind, so what pushes the copter off its path is the wind it has not yet
 * compensated, the difference between the wind and a compensation that follows it with a lag. That is a drift
 * downwind after lift-off (the compensation starts from zero) and the gusts. Gusts are a first-order Gauss-Markov
 * process per horizontal component (standard deviation the turbulence, correlation time {@link #GUST_TIME_S}),
 * from a seeded stream so that a run repeats.
 */
final class WindGusts {

    /** Correlation time of the gusts. */
    static final double GUST_TIME_S = 2.0;
    /** How long the position controller takes to compensate a change of wind. */
    static final double COMPENSATION_TIME_S = 0.5;

    private final double steadyEastMps;
    private final double steadyNorthMps;
    private final double turbulenceMps;
    private final SplittableRandom random;
    private double gustEast;
    private double gustNorth;
    private double compensationEast;
    private double compensationNorth;

    WindGusts(Wind wind, SplittableRandom random) {
        // blowing from fromDeg: the air moves towards fromDeg + 180
        double to = Math.toRadians(wind.fromDeg() + 180);
        this.steadyEastMps = wind.speedMps() * Math.sin(to);
        this.steadyNorthMps = wind.speedMps() * Math.cos(to);
        this.turbulenceMps = wind.turbulenceMps();
        this.random = random;
    }

    static WindGusts calm() {
        return new WindGusts(Wind.CALM, new SplittableRandom(0));
    }

    /** On the ground the controller is reset: it compensates nothing. */
    void landed() {
        compensationEast = 0;
        compensationNorth = 0;
    }

    /** Advances by dt and returns the uncompensated wind {east, north} in m/s, which moves the copter. */
    double[] step(double dt) {
        if (turbulenceMps > 0) {
            double a = Math.exp(-dt / GUST_TIME_S);
            double b = turbulenceMps * Math.sqrt(1 - a * a);
            gustEast = a * gustEast + b * random.nextGaussian();
            gustNorth = a * gustNorth + b * random.nextGaussian();
        }
        double windEast = steadyEastMps + gustEast;
        double windNorth = steadyNorthMps + gustNorth;
        double k = 1 - Math.exp(-dt / COMPENSATION_TIME_S);
        compensationEast += (windEast - compensationEast) * k;
        compensationNorth += (windNorth - compensationNorth) * k;
        return new double[] {windEast - compensationEast, windNorth - compensationNorth};
    }
}
