<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>

  <!-- The build of everything: the protocol API (its own version, docs/protocols.md), the test kit plug-ins are
       unit-tested with, and the application (engine, command line and desktop). -->
  <groupId>org.collisionsim</groupId>
  <artifactId>collisionsim-parent</artifactId>
  <version>0.1.0-SNAPSHOT</version>
  <packaging>pom</packaging>
  <name>CollisionSimulator (build)</name>
  <description>Multicopter communication protocol simulator with beacon-based collision avoidance</description>

  <modules>
    <module>api</module>
    <module>testkit</module>
    <!-- The tutorial's plug-in (docs/protocols.md), a project of its own on the API alone: built and unit-tested
         here, flown by the application's TutorialTest. -->
    <module>examples/neighbours</module>
    <!-- Chapter 2 of the tutorial: vertical separation with the 3-D orders, flown by AltitudeLayersTest. -->
    <module>examples/altitude-layers</module>
    <module>app</module>
  </modules>

  <properties>
    <maven.compiler.release>17</maven.compiler.release>
    <project.build.sourceEncoding>UTF-8</project.build.sourceEncoding>
    <mavlink.version>1.1.11</mavlink.version>
    <picocli.version>4.7.7</picocli.version>
    <proj4j.version>1.4.1</proj4j.version>
    <jackson.version>2.21.4</jackson.version>
    <junit.version>5.14.2</junit.version>
    <assertj.version>3.27.7</assertj.version>
    <jazzer.version>0.30.0</jazzer.version>
    <jfreechart.version>1.5.6</jfreechart.version>
    <progressbar.version>0.10.2</progressbar.version>
    <commons-math3.version>3.6.1</commons-math3.version>
    <flatlaf.version>3.8</flatlaf.version>
    <jxmapviewer.version>2.8</jxmapviewer.version>
    <assertj-swing.version>3.17.1</assertj-swing.version>
    <sshd.version>2.20.1</sshd.version>
    <!-- Tests tagged "sitl" need a real arducopter binary (ARDUCOPTER_BIN); they skip themselves without it. -->
    <!-- Tests tagged "vm" boot real VMs (docs/vagrant.md), "soak" run for minutes beside CPU hogs (docs/performance.md):
         run them with -Dsurefire.excludedGroups= -Dgroups=vm (or soak). -->
    <surefire.excludedGroups>vm,soak</surefire.excludedGroups>
    <!-- The protocol API's own version (semantic versioning, checked against the last release: docs/protocols.md). -->
    <api.version>1.2.0</api.version>
    <!-- The API's last release, which every build's API is checked against (.ci/api-baseline builds it). -->
    <api.baseline.version>1.0.0</api.baseline.version>
    <api.baseline.commit>c11276b2dd9852bf9cd97019fbaef4d876571dd0</api.baseline.commit>
    <!-- Tests run from the top folder: they read missions/, config/ and ns3/ as the launcher's user does. -->
    <top.dir>${maven.multiModuleProjectDirectory}</top.dir>
  </properties>

  <build>
    <pluginManagement>
      <plugins>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-compiler-plugin</artifactId>
          <version>3.13.0</version>
          <configuration>
            <compilerArgs>
              <arg>-Xlint:all,-serial,-processing</arg>
            </compilerArgs>
          </configuration>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-surefire-plugin</artifactId>
          <version>3.5.2</version>
          <configuration>
            <excludedGroups>${surefire.excludedGroups}</excludedGroups>
            <trimStackTrace>false</trimStackTrace>
            <workingDirectory>${top.dir}</workingDirectory>
          </configuration>
        </plugin>
      </plugins>
    </pluginManagement>
  </build>
</project>
