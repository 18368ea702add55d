<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US">
<context>
    <name>rivage::ComparisonController</name>
    <message numerus="yes">
        <location filename="../app/gui/comparison_controller.cc" line="+128"/>
        <source>comparison %1 has no pair %2 (it has %n pair(s), from 0)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
</context>
<context>
    <name>rivage::MainWindow</name>
    <message numerus="yes">
        <location filename="../app/gui/main_window_open.cc" line="+205"/>
        <source>%1: %n survey(s)</source>
        <translation>
            <numerusform>%1: %n survey</numerusform>
            <numerusform>%1: %n surveys</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n frame(s)</source>
        <translation>
            <numerusform>%n frame</numerusform>
            <numerusform>%n frames</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n error(s)</source>
        <translation>
            <numerusform>%n error</numerusform>
            <numerusform>%n errors</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n warning(s)</source>
        <translation>
            <numerusform>%n warning</numerusform>
            <numerusform>%n warnings</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>rivage::TrajectoryMapView</name>
    <message numerus="yes">
        <location filename="../widgets/map/trajectory_map_view.cc" line="+162"/>
        <source>%1 — %n frame(s)</source>
        <translation>
            <numerusform>%1 — %n frame</numerusform>
            <numerusform>%1 — %n frames</numerusform>
        </translation>
    </message>
</context>
</TS>
