<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fr_FR">
<context>
    <name>rivage::FrameView</name>
    <message>
        <location filename="../widgets/viewers/frame_view.cc" line="+24"/>
        <source>No frame selected</source>
        <translation>Aucune image sélectionnée</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Image missing: %1</source>
        <translation>Image manquante : %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Cannot read %1: %2</source>
        <translation>Impossible de lire %1 : %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Survey %1, image %2</source>
        <translation>Relevé %1, image %2</translation>
    </message>
</context>
<context>
    <name>rivage::MainWindow</name>
    <message>
        <location filename="../app/gui/main_window.cc" line="+36"/>
        <source>Rivage — lakeshore survey inspection</source>
        <translation>Rivage — inspection des relevés de rive</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Heading</source>
        <translation>Cap</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>SLAM</source>
        <translation>SLAM</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Import problems</source>
        <translation>Problèmes d’import</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Open a survey folder (File ▸ Open)</source>
        <translation>Ouvrez un dossier de relevé (Fichier ▸ Ouvrir)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;File</source>
        <translation>&amp;Fichier</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Open survey folder…</source>
        <translation>&amp;Ouvrir un dossier de relevé…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Quit</source>
        <translation>&amp;Quitter</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;View</source>
        <translation>&amp;Affichage</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Reset map view</source>
        <translation>&amp;Recadrer la carte</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Help</source>
        <translation>&amp;Aide</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;About Rivage</source>
        <translation>À &amp;propos de Rivage</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>About Rivage</source>
        <translation>À propos de Rivage</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rivage aligns and registers repeated lakeshore surveys so that a person can inspect changes (method of Griffith &amp; Pradalier).</source>
        <translation>Rivage aligne et recale des relevés répétés d’une rive de lac pour qu’une personne puisse en inspecter les changements (méthode de Griffith &amp; Pradalier).</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Open survey folder</source>
        <translation>Ouvrir un dossier de relevé</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Opening %1</source>
        <translation>Ouverture de %1</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>Opening %1…</source>
        <translation>Ouverture de %1…</translation>
    </message>
    <message numerus="yes">
        <location line="+32"/>
        <source>%1: %n survey(s)</source>
        <translation><numerusform>%1 : %n relevé</numerusform><numerusform>%1 : %n relevés</numerusform></translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n frame(s)</source>
        <translation><numerusform>%n image</numerusform><numerusform>%n images</numerusform></translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n error(s)</source>
        <translation><numerusform>%n erreur</numerusform><numerusform>%n erreurs</numerusform></translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n warning(s)</source>
        <translation><numerusform>%n avertissement</numerusform><numerusform>%n avertissements</numerusform></translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Cannot open %1</source>
        <translation>Impossible d’ouvrir %1</translation>
    </message>
</context>
<context>
    <name>rivage::SlamPlot</name>
    <message>
        <location filename="../widgets/plots/slam_plot.cc" line="+25"/>
        <source>Before optimisation</source>
        <translation>Avant optimisation</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>After optimisation</source>
        <translation>Après optimisation</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Mean reprojection error (px)</source>
        <translation>Erreur de reprojection moyenne (px)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>SLAM accuracy per survey</source>
        <translation>Précision du SLAM par relevé</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Before</source>
        <translation>Avant</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>After</source>
        <translation>Après</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Time since survey start (s)</source>
        <translation>Temps depuis le début du relevé (s)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reprojection error (px)</source>
        <translation>Erreur de reprojection (px)</translation>
    </message>
</context>
<context>
    <name>rivage::SurveyPlot</name>
    <message>
        <location filename="../widgets/plots/survey_plot.cc" line="+20"/>
        <source>Boat heading (°)</source>
        <translation>Cap du bateau (°)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Camera pan (°)</source>
        <translation>Orientation de la caméra (°)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Time since survey start (s)</source>
        <translation>Temps depuis le début du relevé (s)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Angle (°)</source>
        <translation>Angle (°)</translation>
    </message>
    <message>
        <location line="+42"/>
        <source>Boat heading (°), survey %1</source>
        <translation>Cap du bateau (°), relevé %1</translation>
    </message>
</context>
<context>
    <name>rivage::SurveyTimeline</name>
    <message>
        <location filename="../widgets/timeline/survey_timeline.cc" line="+22"/>
        <source>Survey:</source>
        <translation>Relevé :</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Survey shown in the viewers and plots</source>
        <translation>Relevé affiché dans les visionneuses et les graphiques</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Current frame (arrow keys step one frame)</source>
        <translation>Image courante (les flèches avancent d’une image)</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>undated</source>
        <translation>sans date</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Frame %1/%2 · image %3 · t+%4 s</source>
        <translation>Image %1/%2 · n° %3 · t+%4 s</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>No survey</source>
        <translation>Aucun relevé</translation>
    </message>
</context>
<context>
    <name>rivage::TaskManager</name>
    <message>
        <location filename="../widgets/tasks/task_manager.cc" line="+92"/>
        <source>cancelled</source>
        <translation>annulé</translation>
    </message>
</context>
<context>
    <name>rivage::TaskProgressWidget</name>
    <message>
        <location filename="../widgets/tasks/task_progress_widget.cc" line="+24"/>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop the running work</source>
        <translation>Arrêter le travail en cours</translation>
    </message>
</context>
<context>
    <name>rivage::TrajectoryMapView</name>
    <message numerus="yes">
        <location filename="../widgets/map/trajectory_map_view.cc" line="+136"/>
        <source>%1 — %n frame(s)</source>
        <translation><numerusform>%1 — %n image</numerusform><numerusform>%1 — %n images</numerusform></translation>
    </message>
</context>
</TS>
