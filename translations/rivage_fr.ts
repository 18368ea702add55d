<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fr_FR">
<context>
    <name>QCustomPlot</name>
    <message>
        <location filename="../widgets/plots/plot_export.cc" line="+35"/>
        <source>%1: unknown format &apos;%2&apos; (use .png, .svg or .pdf)</source>
        <translation>%1 : format « %2 » inconnu (utilisez .png, .svg ou .pdf)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Cannot write %1</source>
        <translation>Impossible d’écrire %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Export as PNG, SVG or PDF…</source>
        <translation>Exporter en PNG, SVG ou PDF…</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+4"/>
        <source>Export plot</source>
        <translation>Exporter le graphique</translation>
    </message>
    <message>
        <location line="-3"/>
        <source>Images (*.png *.svg *.pdf)</source>
        <translation>Images (*.png *.svg *.pdf)</translation>
    </message>
</context>
<context>
    <name>rivage::ChangesPanel</name>
    <message>
        <location filename="../widgets/labels/changes_panel.cc" line="+25"/>
        <source>accepted</source>
        <translation>acceptée</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>rejected</source>
        <translation>rejetée</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>open</source>
        <translation>ouverte</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Suggested changes (strongest first)</source>
        <translation>Changements suggérés (les plus forts d&apos;abord)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Suggest</source>
        <translation>Suggérer</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Find the regions that differ beyond the season (as rivage-cli changes)</source>
        <translation>Trouver les régions qui diffèrent au-delà de la saison (comme rivage-cli changes)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Accept</source>
        <translation>Accepter</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Make an annotation of the selected suggestion, with the category below</source>
        <translation>Faire une annotation de la suggestion choisie, avec la catégorie ci-dessous</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reject</source>
        <translation>Rejeter</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>1 minor, 2 notable, 3 major</source>
        <translation>1 mineure, 2 notable, 3 majeure</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Category</source>
        <translation>Catégorie</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Note</source>
        <translation>Note</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Severity</source>
        <translation>Gravité</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Draw rectangle</source>
        <translation>Tracer un rectangle</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Draw polygon</source>
        <translation>Tracer un polygone</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Click each corner on a viewer; double-click or Enter closes it</source>
        <translation>Cliquez chaque sommet sur une visionneuse ; double-clic ou Entrée le ferme</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Annotations of this comparison</source>
        <translation>Annotations de cette comparaison</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Save edits</source>
        <translation>Enregistrer les modifications</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Give the selected annotation the category, note and severity above</source>
        <translation>Donner à l’annotation sélectionnée la catégorie, la note et la gravité ci-dessus</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Delete</source>
        <translation>Supprimer</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Delete the selected annotation (Ctrl+Z brings it back)</source>
        <translation>Supprimer l’annotation sélectionnée (Ctrl+Z la rétablit)</translation>
    </message>
    <message>
        <location line="+50"/>
        <source>#%1 · pair %2 · score %3 · %4</source>
        <translation>n° %1 · paire %2 · score %3 · %4</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>#%1 · pair %2 image %3 · %4 · severity %5</source>
        <translation>n° %1 · paire %2 image %3 · %4 · gravité %5</translation>
    </message>
</context>
<context>
    <name>rivage::CoarseTruthPanel</name>
    <message>
        <location filename="../widgets/labels/coarse_truth_panel.cc" line="+35"/>
        <source>Step (frames)</source>
        <translation>Pas (images)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Confirm (Enter)</source>
        <translation>Confirmer (Entrée)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Left/Right or the wheel over the target: scroll its frames (Shift: 10); Enter: confirm the match; Up/Down: another reference frame.</source>
        <translation>Gauche/Droite ou la molette sur la cible : faire défiler ses images (Maj : 10) ; Entrée : confirmer la correspondance ; Haut/Bas : une autre image de référence.</translation>
    </message>
    <message numerus="yes">
        <location line="+42"/>
        <source>%n coarse-truth label(s) for these surveys</source>
        <translation>
            <numerusform>%n étiquette de vérité grossière pour ces relevés</numerusform>
            <numerusform>%n étiquettes de vérité grossière pour ces relevés</numerusform>
        </translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Show a comparison to label its coarse alignment</source>
        <translation>Affichez une comparaison pour étiqueter son alignement grossier</translation>
    </message>
    <message>
        <location line="+9"/>
        <location line="+1"/>
        <source>no image for frame %1</source>
        <translation>pas d&apos;image pour l&apos;image %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 frame %2  ↔  %3 frame %4 (%5 from the GPS/compass start)</source>
        <translation>%1 image %2  ↔  %3 image %4 (%5 depuis le départ GPS/compas)</translation>
    </message>
</context>
<context>
    <name>rivage::ComparisonController</name>
    <message>
        <location filename="../app/gui/comparison_controller.cc" line="+134"/>
        <source>unknown survey &apos;%1&apos; (not in the project)</source>
        <translation>relevé « %1 » inconnu (absent du projet)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>no comparison of %2 onto %1 in the project (run: rivage-cli compare P.rivage %1 %2)</source>
        <translation>aucune comparaison de %2 sur %1 dans le projet (lancez : rivage-cli compare P.rivage %1 %2)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>unknown comparison %1</source>
        <translation>comparaison %1 inconnue</translation>
    </message>
    <message numerus="yes">
        <location line="+9"/>
        <source>comparison %1 has no pair %2 (it has %n pair(s), from 0)</source>
        <translation>
            <numerusform>la comparaison %1 n’a pas de paire %2 (elle a %n paire, à partir de 0)</numerusform>
            <numerusform>la comparaison %1 n’a pas de paire %2 (elle a %n paires, à partir de 0)</numerusform>
        </translation>
    </message>
    <message>
        <location line="+57"/>
        <source>%1 · image %2 (reference)</source>
        <translation>%1 · image %2 (référence)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 · image %2 (target)</source>
        <translation>%1 · image %2 (cible)</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>Comparison %1 · pair %2 of %3 · %4</source>
        <translation>Comparaison %1 · paire %2 sur %3 · %4</translation>
    </message>
    <message>
        <location line="+21"/>
        <location line="+13"/>
        <location line="+13"/>
        <source>Loading…</source>
        <translation>Chargement…</translation>
    </message>
    <message>
        <location line="+129"/>
        <source>unreadable cost matrix</source>
        <translation>matrice de coûts illisible</translation>
    </message>
    <message>
        <location line="-161"/>
        <source>frame %1 of the reference is not in the survey</source>
        <translation>l’image %1 de la référence n’est pas dans le relevé</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>, registered</source>
        <translation>, recalée</translation>
    </message>
    <message>
        <location line="+47"/>
        <source>%1 registered onto %2 · image %3</source>
        <translation>%1 recalé sur %2 · image %3</translation>
    </message>
</context>
<context>
    <name>rivage::CorrespondencePanel</name>
    <message>
        <location filename="../widgets/labels/correspondence_panel.cc" line="+30"/>
        <source>Save matches (Enter)</source>
        <translation>Enregistrer les correspondances (Entrée)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pair failed</source>
        <translation>Paire en échec</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No point of A can be found in B</source>
        <translation>Aucun point de A ne se retrouve dans B</translation>
    </message>
    <message>
        <location line="+76"/>
        <source>?</source>
        <translation>?</translation>
    </message>
    <message numerus="yes">
        <location line="+3"/>
        <source>%n match(es); now click the same point in B</source>
        <translation>
            <numerusform>%n correspondance ; cliquez maintenant le même point dans B</numerusform>
            <numerusform>%n correspondances ; cliquez maintenant le même point dans B</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+2"/>
        <source>%n match(es); click a point in A (Backspace: undo the last)</source>
        <translation>
            <numerusform>%n correspondance ; cliquez un point dans A (Retour arrière : annuler la dernière)</numerusform>
            <numerusform>%n correspondances ; cliquez un point dans A (Retour arrière : annuler la dernière)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>rivage::CostMatrixView</name>
    <message>
        <location filename="../widgets/plots/cost_matrix_view.cc" line="+19"/>
        <source>Cost (low: same place)</source>
        <translation>Coût (bas : même lieu)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Alignment path</source>
        <translation>Chemin d’alignement</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Current pair</source>
        <translation>Paire courante</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>Frame of %1 (reference)</source>
        <translation>Image de %1 (référence)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Frame of %1 (target)</source>
        <translation>Image de %1 (cible)</translation>
    </message>
</context>
<context>
    <name>rivage::FlickerPanel</name>
    <message>
        <location filename="../widgets/viewers/flicker_panel.cc" line="+23"/>
        <source>Registered</source>
        <translation>Recalée</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Previous pair (Left, Page Up)</source>
        <translation>Paire précédente (Gauche, Page préc.)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Next pair (Right, Page Down)</source>
        <translation>Paire suivante (Droite, Page suiv.)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Blink</source>
        <translation>Clignoter</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Blink the images (P); Space flips by hand</source>
        <translation>Faire clignoter les images (P) ; Espace bascule à la main</translation>
    </message>
    <message>
        <location line="+4"/>
        <source> ms</source>
        <translation> ms</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Time each image stays on screen</source>
        <translation>Durée d’affichage de chaque image</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Flicker</source>
        <translation>Clignotement</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Difference</source>
        <translation>Différence</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Blend</source>
        <translation>Mélange</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Swipe</source>
        <translation>Rideau</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Flicker: one image at a time · Difference: |A − B| · Blend: A and B mixed · Swipe: A left of the split, B right</source>
        <translation>Clignotement : une image à la fois · Différence : |A − B| · Mélange : A et B mêlées · Rideau : A à gauche de la séparation, B à droite</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Show the target warped onto the reference (else the original)</source>
        <translation>Montrer la cible recalée sur la référence (sinon l’originale)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Blend weight or reveal position</source>
        <translation>Poids du mélange ou position du rideau</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No lock</source>
        <translation>Pas de lien</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Lock zoom</source>
        <translation>Lier le zoom</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Lock zoom + pan</source>
        <translation>Lier zoom + déplacement</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>How the other views follow this one&apos;s zoom and pan</source>
        <translation>Comment les autres vues suivent le zoom et le déplacement de celle-ci</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Fit</source>
        <translation>Ajuster</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fit the image in the view (F)</source>
        <translation>Ajuster l’image à la vue (F)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>1:1</source>
        <translation>1:1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>One image pixel per screen pixel (A)</source>
        <translation>Un pixel d’image par pixel d’écran (A)</translation>
    </message>
</context>
<context>
    <name>rivage::FrameView</name>
    <message>
        <location filename="../widgets/viewers/frame_view.cc" line="+39"/>
        <source>No frame selected</source>
        <translation>Aucune image sélectionnée</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Image missing: %1</source>
        <translation>Image manquante : %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Loading %1…</source>
        <translation>Chargement de %1…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Survey %1, image %2</source>
        <translation>Relevé %1, image %2</translation>
    </message>
</context>
<context>
    <name>rivage::ImageCache</name>
    <message>
        <location filename="../widgets/viewers/image_cache.cc" line="+63"/>
        <source>Cannot read %1: %2</source>
        <translation>Impossible de lire %1 : %2</translation>
    </message>
</context>
<context>
    <name>rivage::JobsPanel</name>
    <message>
        <location filename="../widgets/tasks/jobs_panel.cc" line="+16"/>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 min %2 s</source>
        <translation>%1 min %2 s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 h %2 min</source>
        <translation>%1 h %2 min</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>queued</source>
        <translation>en attente</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>running</source>
        <translation>en cours</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>done</source>
        <translation>terminée</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>failed</source>
        <translation>échouée</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>cancelled</source>
        <translation>annulée</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Clear finished</source>
        <translation>Effacer les terminées</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Remove finished, failed and cancelled tasks from the list</source>
        <translation>Retirer de la liste les tâches terminées, échouées et annulées</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Task</source>
        <translation>Tâche</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>State</source>
        <translation>État</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Progress</source>
        <translation>Avancement</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Elapsed / left</source>
        <translation>Écoulé / restant</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Error</source>
        <translation>Erreur</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop this task</source>
        <translation>Arrêter cette tâche</translation>
    </message>
</context>
<context>
    <name>rivage::LabelController</name>
    <message>
        <location filename="../app/gui/label_controller.cc" line="+120"/>
        <source>Show a registered pair of a project&apos;s comparison to label it: g precise, c coarse, b misaligned (typed in any viewer); Ctrl+Z undoes.</source>
        <translation>Affichez une paire recalée d&apos;une comparaison du projet pour l&apos;étiqueter : g précise, c grossière, b mal alignée (tapées dans n&apos;importe quelle visionneuse) ; Ctrl+Z annule.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Quality</source>
        <translation>Qualité</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Changes</source>
        <translation>Changements</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Coarse truth</source>
        <translation>Vérité grossière</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Correspondences</source>
        <translation>Correspondances</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Study</source>
        <translation>Étude</translation>
    </message>
    <message>
        <location line="+88"/>
        <source>Read-only: %1. Labels and annotations are disabled; close the project in the other process and open it again to label.</source>
        <translation>Lecture seule : %1. Étiquettes et annotations désactivées ; fermez le projet dans l&apos;autre processus puis rouvrez-le pour étiqueter.</translation>
    </message>
    <message>
        <location line="+120"/>
        <source>Undone: %1</source>
        <translation>Annulé : %1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Redone: %1</source>
        <translation>Rétabli : %1</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>Cannot place annotations: %1</source>
        <translation>Impossible de placer les annotations : %1</translation>
    </message>
    <message>
        <location line="+63"/>
        <source> (#%1, survey %2)</source>
        <translation> (n° %1, relevé %2)</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>suggestion #%1</source>
        <translation>suggestion n° %1</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Open a project file to annotate</source>
        <translation>Ouvrez un fichier de projet pour annoter</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Show a pair of a comparison first</source>
        <translation>Affichez d&apos;abord une paire d&apos;une comparaison</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+47"/>
        <location line="+32"/>
        <source>Choose or type a category first</source>
        <translation>Choisissez ou tapez d&apos;abord une catégorie</translation>
    </message>
    <message>
        <location line="-443"/>
        <location line="+215"/>
        <location line="+168"/>
        <location line="+20"/>
        <location line="+55"/>
        <location line="+22"/>
        <location line="+95"/>
        <source>Not stored: %1</source>
        <translation>Non enregistré : %1</translation>
    </message>
    <message>
        <location line="-605"/>
        <source>Suggest changes in comparison %1</source>
        <translation>Suggérer des changements dans la comparaison %1</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Suggest cancelled: nothing was stored</source>
        <translation>Suggestion annulée : rien n’a été enregistré</translation>
    </message>
    <message>
        <location line="+400"/>
        <source>Draw %1 on pair %2</source>
        <translation>Tracé %1 sur la paire %2</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Annotation %1 stored (%2, pair %3, image %4)</source>
        <translation>Annotation %1 enregistrée (%2, paire %3, image %4)</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Annotation %1 is not in the project</source>
        <translation>L’annotation %1 n’est pas dans le projet</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Edit annotation %1</source>
        <translation>Modifier l’annotation %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Annotation %1 saved</source>
        <translation>Annotation %1 enregistrée</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Delete annotation %1</source>
        <translation>Supprimer l’annotation %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Annotation %1 deleted (Ctrl+Z brings it back)</source>
        <translation>Annotation %1 supprimée (Ctrl+Z la rétablit)</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Accept suggestion %1</source>
        <translation>Accepter la suggestion %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Suggestion %1 accepted as annotation %2</source>
        <translation>Suggestion %1 acceptée comme annotation %2</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Suggestion %1 is not in the project</source>
        <translation>La suggestion %1 n’est pas dans le projet</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Reject suggestion %1</source>
        <translation>Rejeter la suggestion %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Suggestion %1 rejected</source>
        <translation>Suggestion %1 rejetée</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Looking for changes in comparison %1…</source>
        <translation>Recherche des changements de la comparaison %1…</translation>
    </message>
    <message>
        <location line="+70"/>
        <source>Coarse truth: frame %1 of %2 is frame %3 of %4</source>
        <translation>Vérité grossière : l’image %1 de %2 est l’image %3 de %4</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Stored: %1</source>
        <translation>Enregistré : %1</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Pair %1 marked failed</source>
        <translation>Paire %1 marquée en échec</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n correspondence(s) on pair %1</source>
        <translation>
            <numerusform>%n correspondance sur la paire %1</numerusform>
            <numerusform>%n correspondances sur la paire %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="-619"/>
        <source>%n suggestion(s)</source>
        <translation>
            <numerusform>%n suggestion</numerusform>
            <numerusform>%n suggestions</numerusform>
        </translation>
    </message>
    <message>
        <location line="+2"/>
        <source>No suggestions: %1</source>
        <translation>Pas de suggestions : %1</translation>
    </message>
    <message>
        <location line="+561"/>
        <location line="+1"/>
        <source>no image of frame %1</source>
        <translation>pas d&apos;image pour l&apos;image %1</translation>
    </message>
</context>
<context>
    <name>rivage::LabelUndo</name>
    <message>
        <location filename="../app/gui/label_undo.cc" line="+54"/>
        <source>The undo history could not be read: %1</source>
        <translation>L’historique d’annulation n’a pas pu être lu : %1</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Open a project file for writing first</source>
        <translation>Ouvrez d’abord un fichier de projet en écriture</translation>
    </message>
</context>
<context>
    <name>rivage::LabelingPanel</name>
    <message>
        <location filename="../widgets/labels/labeling_panel.cc" line="+23"/>
        <source>precise</source>
        <translation>précise</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>coarse</source>
        <translation>grossière</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>misaligned</source>
        <translation>mal alignée</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Precise (G)</source>
        <translation>Précise (G)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Coarse (C)</source>
        <translation>Grossière (C)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Misaligned (B)</source>
        <translation>Mal alignée (B)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Undo</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Redo</source>
        <translation>Rétablir</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>Pair %1 of %2: %3 frame %4 / %5 frame %6 - %7</source>
        <translation>Paire %1 sur %2 : %3 image %4 / %5 image %6 - %7</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>not labelled</source>
        <translation>non étiquetée</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Labelled %1 of %2: precise %3, coarse %4, misaligned %5</source>
        <translation>Étiquetées %1 sur %2 : précises %3, grossières %4, mal alignées %5</translation>
    </message>
</context>
<context>
    <name>rivage::LabelingSession</name>
    <message>
        <location filename="../widgets/labels/labeling_session.cc" line="+58"/>
        <source>Pair %1: %2</source>
        <translation>Paire %1 : %2</translation>
    </message>
</context>
<context>
    <name>rivage::MainWindow</name>
    <message>
        <location filename="../app/gui/main_window.cc" line="+46"/>
        <source>Rivage — lakeshore survey inspection</source>
        <translation>Rivage — inspection des relevés de rive</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>SLAM reprojection</source>
        <translation>Reprojection SLAM</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Quality vs weeks apart</source>
        <translation>Qualité selon l’écart en semaines</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Heading</source>
        <translation>Cap</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Flicker</source>
        <translation>Clignotement</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Side by side</source>
        <translation>Côte à côte</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cost matrix</source>
        <translation>Matrice de coût</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Frame</source>
        <translation>Image</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Timeline</source>
        <translation>Frise</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Plots</source>
        <translation>Graphiques</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Jobs</source>
        <translation>Tâches</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Labels</source>
        <translation>Étiquettes</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Open a project or a survey folder (File menu)</source>
        <translation>Ouvrez un projet ou un dossier de relevé (menu Fichier)</translation>
    </message>
    <message>
        <location line="-26"/>
        <source>Import problems</source>
        <translation>Problèmes d’import</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window_menus.cc" line="+40"/>
        <source>&amp;File</source>
        <translation>&amp;Fichier</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open &amp;project…</source>
        <translation>Ouvrir un &amp;projet…</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Open survey folder…</source>
        <translation>&amp;Ouvrir un dossier de relevé…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Open a &amp;cost matrix (rivage-cli align --out DIR)…</source>
        <translation>Ouvrir une matrice de &amp;coût (rivage-cli align --out DIR)…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open the folder of an alignment</source>
        <translation>Ouvrir le dossier d’un alignement</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Recent</source>
        <translation>&amp;Récents</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Quit</source>
        <translation>&amp;Quitter</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&amp;Compare</source>
        <translation>&amp;Comparer</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Start comparison of the picked surveys</source>
        <translation>&amp;Lancer la comparaison des relevés choisis</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Cancel the running comparison</source>
        <translation>&amp;Annuler la comparaison en cours</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Previous pair</source>
        <translation>Paire &amp;précédente</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Next pair</source>
        <translation>Paire &amp;suivante</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Blink / pause</source>
        <translation>&amp;Clignoter / pause</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Flip</source>
        <translation>&amp;Basculer</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Registered / original target</source>
        <translation>Cible &amp;recalée / originale</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Time-lapse of this place (every comparison)</source>
        <translation>&amp;Série temporelle de ce lieu (toutes les comparaisons)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>F&amp;it images</source>
        <translation>&amp;Ajuster les images</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Actual size (1:1)</source>
        <translation>&amp;Taille réelle (1:1)</translation>
    </message>
    <message>
        <location line="-43"/>
        <source>&amp;View</source>
        <translation>&amp;Affichage</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Reset map view</source>
        <translation>&amp;Recadrer la carte</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reset the panel &amp;layout</source>
        <translation>Réinitialiser la &amp;disposition des panneaux</translation>
    </message>
    <message>
        <location line="+43"/>
        <source>&amp;Settings</source>
        <translation>&amp;Réglages</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Keyboard shortcuts…</source>
        <translation>&amp;Raccourcis clavier…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Help</source>
        <translation>&amp;Aide</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Shortcuts help</source>
        <translation>Aide des &amp;raccourcis</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Shortcuts</source>
        <translation>Raccourcis</translation>
    </message>
    <message>
        <location line="+5"/>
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
        <location line="+4"/>
        <source>Main</source>
        <translation>Principale</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>Open survey folder</source>
        <translation>Ouvrir un dossier de relevé</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Open project</source>
        <translation>Ouvrir un projet</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Rivage projects (*.rivage)</source>
        <translation>Projets Rivage (*.rivage)</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window_open.cc" line="+38"/>
        <source>Opening %1</source>
        <translation>Ouverture de %1</translation>
    </message>
    <message>
        <location line="+90"/>
        <source>Reading the cost matrix %1</source>
        <translation>Lecture de la matrice de coût %1</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>A</source>
        <translation>A</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>B</source>
        <translation>B</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cost matrix of %1</source>
        <translation>Matrice de coût de %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Cannot read the cost matrix of %1</source>
        <translation>Impossible de lire la matrice de coût de %1</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Opening %1…</source>
        <translation>Ouverture de %1…</translation>
    </message>
    <message>
        <location line="+42"/>
        <source>read-only, labels disabled: %1</source>
        <translation>lecture seule, étiquettes désactivées : %1</translation>
    </message>
    <message numerus="yes">
        <location line="+7"/>
        <source>%1: %n survey(s)</source>
        <translation>
            <numerusform>%1 : %n relevé</numerusform>
            <numerusform>%1 : %n relevés</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n frame(s)</source>
        <translation>
            <numerusform>%n image</numerusform>
            <numerusform>%n images</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n error(s)</source>
        <translation>
            <numerusform>%n erreur</numerusform>
            <numerusform>%n erreurs</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n warning(s)</source>
        <translation>
            <numerusform>%n avertissement</numerusform>
            <numerusform>%n avertissements</numerusform>
        </translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Cannot open %1</source>
        <translation>Impossible d’ouvrir %1</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window_compare.cc" line="+70"/>
        <source>Pick a reference and a different target on the timeline of a project first</source>
        <translation>Choisissez d’abord une référence et une cible différente sur la frise d’un projet</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>A comparison is already running (cancel it in Jobs)</source>
        <translation>Une comparaison est déjà en cours (annulez-la dans Tâches)</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Comparing %1 onto %2…</source>
        <translation>Comparaison de %1 sur %2…</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Comparison of %1 onto %2 cancelled</source>
        <translation>Comparaison de %1 sur %2 annulée</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Comparison of %1 onto %2 done</source>
        <translation>Comparaison de %1 sur %2 terminée</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Comparison of %1 onto %2 failed: %3</source>
        <translation>Échec de la comparaison de %1 sur %2 : %3</translation>
    </message>
</context>
<context>
    <name>rivage::ProjectTimeline</name>
    <message>
        <location filename="../widgets/timeline/project_timeline.cc" line="+24"/>
        <source>Click: reference survey · Shift+click or right-click: target · Left/Right then R or T with the keyboard</source>
        <translation>Clic : relevé de référence · Maj+clic ou clic droit : cible · au clavier, Gauche/Droite puis R ou T</translation>
    </message>
    <message>
        <location line="+81"/>
        <source>No survey in the project</source>
        <translation>Aucun relevé dans le projet</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>%1 w</source>
        <translation>%1 sem.</translation>
    </message>
    <message>
        <location line="+45"/>
        <source>R</source>
        <comment>reference survey</comment>
        <translation>R</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>T</source>
        <comment>target survey</comment>
        <translation>C</translation>
    </message>
</context>
<context>
    <name>rivage::QualityPlot</name>
    <message>
        <location filename="../widgets/plots/quality_plot.cc" line="+16"/>
        <source>Precise</source>
        <translation>Précise</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Coarse</source>
        <translation>Grossière</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Misaligned</source>
        <translation>Mal alignée</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Weeks between the surveys</source>
        <translation>Semaines entre les relevés</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Share of pairs (%)</source>
        <translation>Part des paires (%)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Registration quality against time apart</source>
        <translation>Qualité du recalage selon le temps écoulé</translation>
    </message>
</context>
<context>
    <name>rivage::ShortcutsDialog</name>
    <message>
        <location filename="../app/gui/shortcuts.cc" line="+46"/>
        <source>Keyboard shortcuts</source>
        <translation>Raccourcis clavier</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Action</source>
        <translation>Action</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Shortcut</source>
        <translation>Raccourci</translation>
    </message>
    <message>
        <location line="+56"/>
        <source>In the flicker and side-by-side viewers</source>
        <translation>Dans les visionneuses clignotante et côte à côte</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Space</source>
        <translation>Espace</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Flip to the other image (and pause)</source>
        <translation>Basculer sur l’autre image (et mettre en pause)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Blink / pause</source>
        <translation>Clignoter / pause</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Left, Right, Page Up, Page Down</source>
        <translation>Gauche, Droite, Page préc., Page suiv.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Previous / next pair</source>
        <translation>Paire précédente / suivante</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Zoom in, zoom out, fit, 1:1</source>
        <translation>Zoom avant, zoom arrière, ajuster, 1:1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Wheel, drag</source>
        <translation>Molette, glisser</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Zoom about the cursor, pan</source>
        <translation>Zoomer autour du curseur, déplacer</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>On the timeline</source>
        <translation>Sur la frise</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Click, Shift+click</source>
        <translation>Clic, Maj+clic</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pick the reference, the target</source>
        <translation>Choisir la référence, la cible</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Left, Right then R, T</source>
        <translation>Gauche, Droite puis R, T</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Pick with the keyboard</source>
        <translation>Choisir au clavier</translation>
    </message>
</context>
<context>
    <name>rivage::SideBySideView</name>
    <message>
        <location filename="../widgets/viewers/side_by_side_view.cc" line="+42"/>
        <source>Move the mouse over either image: its match is marked in the other</source>
        <translation>Survolez l’une des images : le point correspondant est marqué dans l’autre</translation>
    </message>
    <message>
        <location line="+51"/>
        <source>A (%1, %2) → B (%3, %4)</source>
        <translation>A (%1, %2) → B (%3, %4)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>A (%1, %2): no match</source>
        <translation>A (%1, %2) : pas de correspondance</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>B (%1, %2) ← A (%3, %4)</source>
        <translation>B (%1, %2) ← A (%3, %4)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>B (%1, %2): no match</source>
        <translation>B (%1, %2) : pas de correspondance</translation>
    </message>
</context>
<context>
    <name>rivage::SlamPlot</name>
    <message>
        <location filename="../widgets/plots/slam_plot.cc" line="+26"/>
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
        <location line="+4"/>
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
    <name>rivage::StudyPlot</name>
    <message>
        <location filename="../widgets/labels/study_plot.cc" line="+36"/>
        <source>labels</source>
        <translation>étiquettes</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>displacement (pixels)</source>
        <translation>déplacement (pixels)</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>Clicked correspondences: %n point(s)</source>
        <translation>
            <numerusform>Correspondances cliquées : %n point</numerusform>
            <numerusform>Correspondances cliquées : %n points</numerusform>
        </translation>
    </message>
    <message>
        <location line="+3"/>
        <source>time per label (s)</source>
        <translation>temps par étiquette (s)</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>Time per correspondence label: %n label(s)</source>
        <translation>
            <numerusform>Temps par étiquette de correspondance : %n étiquette</numerusform>
            <numerusform>Temps par étiquette de correspondance : %n étiquettes</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n interrupted (over 3 min) left out</source>
        <translation>
            <numerusform>%n interrompue (plus de 3 min) écartée</numerusform>
            <numerusform>%n interrompues (plus de 3 min) écartées</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>rivage::SurveyPlot</name>
    <message>
        <location filename="../widgets/plots/survey_plot.cc" line="+21"/>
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
        <location filename="../widgets/tasks/task_manager.cc" line="+98"/>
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
        <location filename="../widgets/map/trajectory_map_view.cc" line="+166"/>
        <source>%1 — %n frame(s)</source>
        <translation>
            <numerusform>%1 — %n image</numerusform>
            <numerusform>%1 — %n images</numerusform>
        </translation>
    </message>
    <message>
        <location line="+154"/>
        <source>Survey %1 · image %2 · t+%3 s</source>
        <translation>Relevé %1 · image %2 · t+%3 s</translation>
    </message>
</context>
</TS>
