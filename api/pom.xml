<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>

  <parent>
    <groupId>org.collisionsim</groupId>
    <artifactId>collisionsim-parent</artifactId>
    <version>0.1.0-SNAPSHOT</version>
  </parent>

  <!-- The protocol API, all a plug-in compiles against: no dependency, its own semantic version (docs/protocols.md).
       A plug-in jar sees these classes and the Java platform only. -->
  <artifactId>collisionsim-api</artifactId>
  <version>${api.version}</version>
  <name>CollisionSimulator protocol API</name>

  <dependencies>
    <dependency>
      <groupId>org.junit.jupiter</groupId>
      <artifactId>junit-jupiter</artifactId>
      <version>${junit.version}</version>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>org.assertj</groupId>
      <artifactId>assertj-core</artifactId>
      <version>${assertj.version}</version>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-compiler-plugin</artifactId>
      </plugin>
      <!-- Installed with its sources and javadoc, so a researcher's IDE shows both. -->
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-source-plugin</artifactId>
        <version>3.3.1</version>
        <executions>
          <execution>
            <id>sources</id>
            <goals><goal>jar-no-fork</goal></goals>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-javadoc-plugin</artifactId>
        <version>3.11.2</version>
        <configuration>
          <quiet>true</quiet>
          <doclint>all,-missing</doclint>
        </configuration>
        <executions>
          <execution>
            <id>javadoc</id>
            <goals><goal>jar</goal></goals>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>

  <profiles>
    <!-- The compatibility check against the last release (api/baseline), when .ci/api-baseline has built it:
         an incompatible change without a major version, or an addition without a minor one, fails the build. -->
    <profile>
      <id>api-check</id>
      <activation>
        <file>
          <exists>${basedir}/../target/api-baseline/commit</exists>
        </file>
      </activation>
      <build>
        <plugins>
          <plugin>
            <groupId>com.github.siom79.japicmp</groupId>
            <artifactId>japicmp-maven-plugin</artifactId>
            <version>0.23.1</version>
            <configuration>
              <oldVersion>
                <file>
                  <path>${basedir}/../target/api-baseline/collisionsim-api-${api.baseline.version}.jar</path>
                </file>
              </oldVersion>
              <newVersion>
                <file>
                  <path>${project.build.directory}/${project.artifactId}-${project.version}.jar</path>
                </file>
              </newVersion>
              <parameter>
                <breakBuildBasedOnSemanticVersioning>true</breakBuildBasedOnSemanticVersioning>
                <breakBuildOnBinaryIncompatibleModifications>true</breakBuildOnBinaryIncompatibleModifications>
                <!-- a method added to DroneContext or Radio breaks the source of their implementations only: the engine
                     and the test kit, built with the API; a plug-in calls them -->
                <breakBuildOnSourceIncompatibleModifications>false</breakBuildOnSourceIncompatibleModifications>
                <onlyModified>true</onlyModified>
                <skipHtmlReport>true</skipHtmlReport>
              </parameter>
            </configuration>
            <executions>
              <execution>
                <id>api-check</id>
                <phase>verify</phase>
                <goals><goal>cmp</goal></goals>
              </execution>
            </executions>
          </plugin>
        </plugins>
      </build>
    </profile>
  </profiles>
</project>
