<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US">
<context>
    <name>rivage::CoarseTruthPanel</name>
    <message numerus="yes">
        <location filename="../widgets/labels/coarse_truth_panel.cc" line="+90"/>
        <source>%n coarse-truth label(s) for these surveys</source>
        <translation>
            <numerusform>%n coarse-truth label for these surveys</numerusform>
            <numerusform>%n coarse-truth labels for these surveys</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>rivage::ComparisonController</name>
    <message numerus="yes">
        <location filename="../app/gui/comparison_controller.cc" line="+155"/>
        <source>comparison %1 has no pair %2 (it has %n pair(s), from 0)</source>
        <translation>
            <numerusform>comparison %1 has no pair %2 (it has %n pair, from 0)</numerusform>
            <numerusform>comparison %1 has no pair %2 (it has %n pairs, from 0)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>rivage::CorrespondencePanel</name>
    <message numerus="yes">
        <location filename="../widgets/labels/correspondence_panel.cc" line="+111"/>
        <source>%n match(es); now click the same point in B</source>
        <translation>
            <numerusform>%n match; now click the same point in B</numerusform>
            <numerusform>%n matches; now click the same point in B</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+2"/>
        <source>%n match(es); click a point in A (Backspace: undo the last)</source>
        <translation>
            <numerusform>%n match; click a point in A (Backspace: undo the last)</numerusform>
            <numerusform>%n matches; click a point in A (Backspace: undo the last)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>rivage::LabelController</name>
    <message numerus="yes">
        <location filename="../app/gui/label_controller.cc" line="+82"/>
        <source>%n suggestion(s)</source>
        <translation>
            <numerusform>%n suggestion</numerusform>
            <numerusform>%n suggestions</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+619"/>
        <source>%n correspondence(s) on pair %1</source>
        <translation>
            <numerusform>%n correspondence on pair %1</numerusform>
            <numerusform>%n correspondences on pair %1</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>rivage::MainWindow</name>
    <message numerus="yes">
        <location filename="../app/gui/main_window_open.cc" line="+221"/>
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
    <name>rivage::StudyPlot</name>
    <message numerus="yes">
        <location filename="../widgets/labels/study_plot.cc" line="+60"/>
        <source>Clicked correspondences: %n point(s)</source>
        <translation>
            <numerusform>Clicked correspondences: %n point</numerusform>
            <numerusform>Clicked correspondences: %n points</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+4"/>
        <source>Time per correspondence label: %n label(s)</source>
        <translation>
            <numerusform>Time per correspondence label: %n label</numerusform>
            <numerusform>Time per correspondence label: %n labels</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n interrupted (over 3 min) left out</source>
        <translation>
            <numerusform>%n interrupted (over 3 min) left out</numerusform>
            <numerusform>%n interrupted (over 3 min) left out</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>rivage::TrajectoryMapView</name>
    <message numerus="yes">
        <location filename="../widgets/map/trajectory_map_view.cc" line="+166"/>
        <source>%1 — %n frame(s)</source>
        <translation>
            <numerusform>%1 — %n frame</numerusform>
            <numerusform>%1 — %n frames</numerusform>
        </translation>
    </message>
</context>
</TS>
