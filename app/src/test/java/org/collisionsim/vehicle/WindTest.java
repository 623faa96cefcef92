package org.collisionsim.vehicle;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.collisionsim.api.InputException;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/** {@code --wind SPEED,DIR[,TURBULENCE]}. */
class WindTest {

    @Test
    void readsSpeedDirectionAndOptionalTurbulence() throws Exception {
        assertThat(Wind.parse("--wind", "5,270")).isEqualTo(new Wind(5, 270, 0));
        assertThat(Wind.parse("--wind", " 4.5 , 90 , 1.5 ")).isEqualTo(new Wind(4.5, 90, 1.5));
        assertThat(Wind.parse("--wind", "4.5,90,1.5").spec()).isEqualTo("4.5,90,1.5");
        assertThat(Wind.CALM.calm()).isTrue();
    }

    @ParameterizedTest
    @ValueSource(strings = {"5", "5,270,1,2", "x,270", "5,360", "-1,0", "5,0,-1", "60,0", "5,NaN"})
    void badWindIsOneLineNamingTheOption(String text) {
        assertThatThrownBy(() -> Wind.parse("--wind", text)).isInstanceOf(InputException.class)
                .hasMessageStartingWith("--wind: ").hasMessageNotContaining("\n");
    }
}
