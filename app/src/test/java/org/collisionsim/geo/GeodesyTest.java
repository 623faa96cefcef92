package org.collisionsim.geo;

import org.collisionsim.api.GeoPoint;
import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;

class GeodesyTest {

    @Test
    void oneDegreeOfLatitudeIsAbout111Km() {
        double d = Geodesy.horizontalDistanceM(new GeoPoint(39, -0.35, 0), new GeoPoint(40, -0.35, 0));
        assertThat(d).isCloseTo(111_195, within(5.0));
    }

    @Test
    void oneDegreeOfLongitudeShrinksWithTheCosineOfLatitude() {
        double atEquator = Geodesy.horizontalDistanceM(new GeoPoint(0, 10, 0), new GeoPoint(0, 11, 0));
        double at60 = Geodesy.horizontalDistanceM(new GeoPoint(60, 10, 0), new GeoPoint(60, 11, 0));
        assertThat(atEquator).isCloseTo(111_195, within(5.0));
        assertThat(at60).isCloseTo(atEquator / 2, within(20.0));
    }

    @Test
    void distanceIgnoresAltitudeAndIsSymmetric() {
        GeoPoint a = new GeoPoint(39.48, -0.35, 0);
        GeoPoint b = new GeoPoint(39.47, -0.34, 100);
        assertThat(Geodesy.horizontalDistanceM(a, b)).isEqualTo(Geodesy.horizontalDistanceM(b, a.withAltM(50)));
        assertThat(Geodesy.horizontalDistanceM(a, a)).isZero();
    }

    @Test
    void threeDimensionalDistanceCombinesHorizontalAndVertical() {
        GeoPoint a = new GeoPoint(39.48, -0.35, 10);
        GeoPoint above = a.withAltM(40);
        assertThat(Geodesy.distance3dM(a, above)).isCloseTo(30, within(1e-9));

        // 300 m north and 400 m up: 500 m.
        GeoPoint b = new GeoPoint(39.48 + 300 / 111_194.93, -0.35, 410);
        assertThat(Geodesy.horizontalDistanceM(a, b)).isCloseTo(300, within(0.01));
        assertThat(Geodesy.distance3dM(a, b)).isCloseTo(500, within(0.01));
    }

    @Test
    void bearings() {
        GeoPoint o = new GeoPoint(39.48, -0.35, 0);
        assertThat(Geodesy.bearingDeg(o, new GeoPoint(39.49, -0.35, 0))).isCloseTo(0, within(1e-9));
        assertThat(Geodesy.bearingDeg(o, new GeoPoint(39.48, -0.34, 0))).isCloseTo(90, within(0.01));
        assertThat(Geodesy.bearingDeg(o, new GeoPoint(39.47, -0.35, 0))).isCloseTo(180, within(1e-9));
        assertThat(Geodesy.bearingDeg(o, new GeoPoint(39.48, -0.36, 0))).isCloseTo(270, within(0.01));
    }
}
