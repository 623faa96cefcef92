package org.collisionsim.geo;

import org.collisionsim.api.GeoPoint;
import org.collisionsim.api.UtmPoint;
import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

class UtmTest {

    /**
     * Expected easting/northing from the Krüger series (Karney 2011, 4th order in n, WGS84, k0 = 0.9996),
     * computed apart from proj4j; the series is good to well under a millimetre, the tolerance is 1 m.
     */
    @ParameterizedTest(name = "{0}")
    @CsvSource({
            "Valencia,            39.48,    -0.35,     30, false, 727925.405, 4373397.513",
            "crop field,          38.97444382788777, -3.664540323594405, 30, false, 442435.321, 4314150.569",
            "Sydney,             -33.8688, 151.2093,   56, true,  334368.634, 6250948.345",
            "Reykjavik,           64.1466, -21.9426,   27, false, 454138.377, 7113689.869",
            "zone 1 meridian,     51.0,   -177.0,       1, false, 500000.000, 5649824.888",
            "zone 1 south,       -14.0,   -176.0,       1, true,  607995.652, 8452045.680",
            "zone 60 south,      -41.0,    178.5,      60, true,  626154.332, 5460159.418",
            "zone 60 north,       65.0,    179.5,      60, false, 617867.608, 7210785.630",
            "equator,              0.0,      3.0,      31, false, 500000.000,       0.000"})
    void knownPoints(String place, double lat, double lon, int zone, boolean south, double e, double n) {
        GeoPoint p = new GeoPoint(lat, lon, 12.5);
        Utm utm = Utm.containing(p);

        UtmPoint u = utm.toUtm(p);

        assertThat(utm.zone()).isEqualTo(zone);
        assertThat(utm.south()).isEqualTo(south);
        assertThat(u.zone()).isEqualTo(zone);
        assertThat(u.south()).isEqualTo(south);
        assertThat(u.eastingM()).isCloseTo(e, within(1.0));
        assertThat(u.northingM()).isCloseTo(n, within(1.0));
        assertThat(u.altM()).isEqualTo(12.5);
    }

    @ParameterizedTest
    @CsvSource({"39.48, -0.35", "-33.8688, 151.2093", "51.0, -179.9", "-41.0, 179.99", "0.0, 0.0", "-0.0001, 3.0",
            "83.9, 10.0", "-79.9, -60.0"})
    void roundTripWithinATenMillionthOfADegree(double lat, double lon) {
        GeoPoint p = new GeoPoint(lat, lon, 7);
        Utm utm = Utm.containing(p);

        GeoPoint back = utm.toGeo(utm.toUtm(p));

        assertThat(back.latDeg()).isCloseTo(lat, within(1e-7));
        assertThat(back.lonDeg()).isCloseTo(lon, within(1e-7));
        assertThat(back.altM()).isEqualTo(7);
    }

    @Test
    void aFixedZoneProjectsPointsOfTheNeighbourZone() {
        // A scenario keeps the zone of its first point: 0.1° east of the 30/31 border, still in zone 30.
        Utm zone30 = Utm.zone(30, false);
        GeoPoint p = new GeoPoint(39.48, 0.1, 0);

        UtmPoint u = zone30.toUtm(p);

        assertThat(u.zone()).isEqualTo(30);
        assertThat(u.eastingM()).isGreaterThan(zone30.toUtm(new GeoPoint(39.48, -0.35, 0)).eastingM());
        GeoPoint back = zone30.toGeo(u);
        assertThat(back.lonDeg()).isCloseTo(0.1, within(1e-7));
    }

    @Test
    void toGeoHonoursThePointsOwnZone() {
        GeoPoint sydney = new GeoPoint(-33.8688, 151.2093, 0);
        UtmPoint u = Utm.containing(sydney).toUtm(sydney);

        GeoPoint back = Utm.zone(30, false).toGeo(u);

        assertThat(back.latDeg()).isCloseTo(sydney.latDeg(), within(1e-7));
        assertThat(back.lonDeg()).isCloseTo(sydney.lonDeg(), within(1e-7));
    }

    @Test
    void zoneNumbers() {
        assertThat(Utm.zoneOf(-180)).isEqualTo(1);
        assertThat(Utm.zoneOf(-174.0001)).isEqualTo(1);
        assertThat(Utm.zoneOf(-174)).isEqualTo(2);
        assertThat(Utm.zoneOf(-0.35)).isEqualTo(30);
        assertThat(Utm.zoneOf(0)).isEqualTo(31);
        assertThat(Utm.zoneOf(179.9)).isEqualTo(60);
        assertThat(Utm.zoneOf(180)).isEqualTo(60);
        assertThatThrownBy(() -> Utm.zone(0, false)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> Utm.zone(61, true)).isInstanceOf(IllegalArgumentException.class);
    }

    @Test
    void utmDistancesMatchGeodesyAtDroneRanges() {
        GeoPoint a = new GeoPoint(39.48002291664762, -0.349832986208919, 5);
        GeoPoint b = new GeoPoint(39.47987251755895, -0.3323858446839183, 25);
        Utm utm = Utm.containing(a);

        UtmPoint ua = utm.toUtm(a);
        UtmPoint ub = utm.toUtm(b);

        // Grid distance differs from the ground by the scale factor (~1.0003 here) and the sphere model by < 0.5 %.
        assertThat(ua.horizontalDistanceM(ub)).isCloseTo(Geodesy.horizontalDistanceM(a, b), within(7.5));
        double h = ua.horizontalDistanceM(ub);
        assertThat(ua.distance3dM(ub)).isCloseTo(Math.sqrt(h * h + 400), within(1e-9));
    }
}
