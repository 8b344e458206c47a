<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fr" sourcelanguage="en">
<context>
    <name>gazelab</name>
    <message>
        <location filename="../ui/i18n/language.cc" line="39"/>
        <source>The lab file was refused:
%1</source>
        <translation>Le fichier de laboratoire a été refusé :
%1</translation>
    </message>
</context>
<context>
    <name>gazelab::CalibrationWizard</name>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="75"/>
        <source>Capture (Space)</source>
        <translation>Saisir (Espace)</translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="77"/>
        <source>Calibrate</source>
        <translation>Calibrer</translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="88"/>
        <source>Calibrating…</source>
        <translation>Calibrage…</translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="92"/>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="110"/>
        <source>File:</source>
        <translation>Fichier :</translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="114"/>
        <source>Browse…</source>
        <translation>Parcourir…</translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="126"/>
        <source>Back to capture</source>
        <translation>Retour à la saisie</translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="127"/>
        <source>Save</source>
        <translation>Enregistrer</translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="137"/>
        <source>View</source>
        <translation>Vue</translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="137"/>
        <source>Error (px)</source>
        <translation>Erreur (px)</translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="137"/>
        <source>Use</source>
        <translation>Usage</translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="144"/>
        <source>Drop selected views</source>
        <translation>Retirer les vues choisies</translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="156"/>
        <source>Use it in a new lab file, %1 (this lab as GazeLab ships it, with [calibrations] %2), and reload the lab</source>
        <translation>L’utiliser dans un nouveau fichier de laboratoire, %1 (ce laboratoire tel que GazeLab le fournit, avec [calibrations] %2), et recharger le laboratoire</translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="158"/>
        <source>Use it in the lab file %1 ([calibrations] %2) and reload the lab</source>
        <translation>L’utiliser dans le fichier de laboratoire %1 ([calibrations] %2) et recharger le laboratoire</translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="164"/>
        <source>Save the calibration</source>
        <translation>Enregistrer le calibrage</translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="164"/>
        <source>OpenCV YAML (*.yaml *.yml)</source>
        <translation>YAML OpenCV (*.yaml *.yml)</translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="240"/>
        <source>Board found: press Space to capture this view.</source>
        <translation>Mire trouvée : appuyez sur Espace pour saisir cette vue.</translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="241"/>
        <source>No board in view: hold the whole board in front of the camera.</source>
        <translation>Aucune mire en vue : tenez la mire entière devant la caméra.</translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="266"/>
        <source>view %1</source>
        <translation>vue %1</translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="284"/>
        <source>No board in view: nothing captured.</source>
        <translation>Aucune mire en vue : rien n&apos;a été saisi.</translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="290"/>
        <source>The board is moving: hold it still, then press Space.</source>
        <translation>La mire bouge : tenez-la immobile, puis appuyez sur Espace.</translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="297"/>
        <source>The board is where %1 was: move or tilt it, then press Space.</source>
        <translation>La mire est là où était %1 : déplacez-la ou inclinez-la, puis appuyez sur Espace.</translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="301"/>
        <source>Captured %1.</source>
        <translation>%1 saisie.</translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="319"/>
        <source>Needs at least %1 views in the fit</source>
        <translation>Il faut au moins %1 vues dans l&apos;ajustement</translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="330"/>
        <source>held out</source>
        <translation>hors ajustement</translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="330"/>
        <source>fit</source>
        <translation>ajustement</translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="367"/>
        <source>Capture at least %1 views for the fit first (%2 so far).</source>
        <translation>Saisissez d&apos;abord au moins %1 vues pour l&apos;ajustement (%2 jusqu&apos;ici).</translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="374"/>
        <source>Calibrating from %1 views…</source>
        <translation>Calibrage à partir de %1 vues…</translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="387"/>
        <source>Cancelled.</source>
        <translation>Annulé.</translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="400"/>
        <source>The calibration did not finish: %1</source>
        <translation>Le calibrage n&apos;a pas abouti : %1</translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="406"/>
        <source>Held-out check: no views were held out.</source>
        <translation>Contrôle hors ajustement : aucune vue n&apos;a été tenue à part.</translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="407"/>
        <source>Held-out check: %1 px over the views kept out of the fit.</source>
        <translation>Contrôle hors ajustement : %1 px sur les vues tenues hors de l&apos;ajustement.</translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="421"/>
        <source>Not saved: %1</source>
        <translation>Non enregistré : %1</translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="428"/>
        <source>Saved to %1.</source>
        <translation>Enregistré dans %1.</translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="435"/>
        <source>Saved to %1, but not put into the lab file: %2</source>
        <translation>Enregistré dans %1, mais pas ajouté au fichier de laboratoire : %2</translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="438"/>
        <source>Saved to %1 and put into the lab file %2; the lab reloads with it.</source>
        <translation>Enregistré dans %1 et ajouté au fichier de laboratoire %2 ; le laboratoire se recharge avec.</translation>
    </message>
</context>
<context>
    <name>gazelab::CoverageView</name>
    <message>
        <location filename="../ui/calibration/coverage_view.cc" line="18"/>
        <source>X</source>
        <translation>X</translation>
    </message>
    <message>
        <location filename="../ui/calibration/coverage_view.cc" line="18"/>
        <source>Y</source>
        <translation>Y</translation>
    </message>
    <message>
        <location filename="../ui/calibration/coverage_view.cc" line="18"/>
        <source>Size</source>
        <translation>Taille</translation>
    </message>
    <message>
        <location filename="../ui/calibration/coverage_view.cc" line="18"/>
        <source>Skew</source>
        <translation>Biais</translation>
    </message>
</context>
<context>
    <name>gazelab::GazeCalibrationPage</name>
    <message>
        <location filename="../ui/tracking/gaze_calibration_page.cc" line="29"/>
        <source>Participant gaze calibration</source>
        <translation>Étalonnage du regard du participant</translation>
    </message>
    <message>
        <location filename="../ui/tracking/gaze_calibration_page.cc" line="105"/>
        <source>Ask the participant to look at the targets the lab names (the robot&apos;s face, its hands, the table&apos;s markers) while the gaze is collected. The first 60% of the frames fit the bias, the rest measure it.</source>
        <translation>Demandez au participant de regarder les cibles que le labo nomme (le visage du robot, ses mains, les marqueurs de la table) pendant la collecte du regard. Les premiers 60 % des images ajustent le biais, le reste le mesure.</translation>
    </message>
    <message>
        <location filename="../ui/tracking/gaze_calibration_page.cc" line="40"/>
        <source>Participant ID</source>
        <translation>Identifiant du participant</translation>
    </message>
    <message>
        <location filename="../ui/tracking/gaze_calibration_page.cc" line="43"/>
        <source>The targets the lab names</source>
        <translation>Les cibles que le laboratoire nomme</translation>
    </message>
    <message>
        <location filename="../ui/tracking/gaze_calibration_page.cc" line="44"/>
        <source>The robot&apos;s face after it speaks (no targets)</source>
        <translation>Le visage du robot après qu&apos;il parle (sans cibles)</translation>
    </message>
    <message>
        <location filename="../ui/tracking/gaze_calibration_page.cc" line="45"/>
        <source>Frames</source>
        <translation>Images</translation>
    </message>
    <message>
        <location filename="../ui/tracking/gaze_calibration_page.cc" line="50"/>
        <source>Method</source>
        <translation>Méthode</translation>
    </message>
    <message>
        <location filename="../ui/tracking/gaze_calibration_page.cc" line="55"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location filename="../ui/tracking/gaze_calibration_page.cc" line="56"/>
        <source>Collect for</source>
        <translation>Collecter pendant</translation>
    </message>
    <message>
        <location filename="../ui/tracking/gaze_calibration_page.cc" line="59"/>
        <source>Profile file</source>
        <translation>Fichier de profil</translation>
    </message>
    <message>
        <location filename="../ui/tracking/gaze_calibration_page.cc" line="69"/>
        <source>Press Collect when the participant is seated.</source>
        <translation>Appuyez sur Collecter quand le participant est assis.</translation>
    </message>
    <message>
        <location filename="../ui/tracking/gaze_calibration_page.cc" line="79"/>
        <source>Collect</source>
        <translation>Collecter</translation>
    </message>
    <message>
        <location filename="../ui/tracking/gaze_calibration_page.cc" line="81"/>
        <source>Save and apply</source>
        <translation>Enregistrer et appliquer</translation>
    </message>
    <message>
        <location filename="../ui/tracking/gaze_calibration_page.cc" line="84"/>
        <source>Close</source>
        <translation>Fermer</translation>
    </message>
    <message>
        <location filename="../ui/tracking/gaze_calibration_page.cc" line="102"/>
        <source>Ask the participant to sit and talk with the robot as they like: no targets are named. The robot speaks every few seconds, and the gaze 1-2 s after each remark, when a listener turns to the speaker, is kept. The first 60% of the frames fit the bias, the rest measure it.</source>
        <translation>Demandez au participant de s’asseoir et de parler avec le robot à sa guise : aucune cible n’est nommée. Le robot parle toutes les quelques secondes, et le regard 1 à 2 s après chaque remarque, quand un auditeur se tourne vers celui qui parle, est conservé. Les premiers 60 % des images ajustent le biais, le reste le mesure.</translation>
    </message>
    <message>
        <location filename="../ui/tracking/gaze_calibration_page.cc" line="127"/>
        <source>Collecting: the robot speaks now and then; the participant need do nothing…</source>
        <translation>Collecte : le robot parle de temps en temps ; le participant n&apos;a rien à faire…</translation>
    </message>
    <message>
        <location filename="../ui/tracking/gaze_calibration_page.cc" line="128"/>
        <source>Collecting: the participant looks at the targets the lab names…</source>
        <translation>Collecte : le participant regarde les cibles que le labo nomme…</translation>
    </message>
    <message>
        <location filename="../ui/tracking/gaze_calibration_page.cc" line="161"/>
        <source>Collecting: %1 frames after %2 remarks</source>
        <translation>Collecte : %1 images après %2 remarques</translation>
    </message>
    <message>
        <location filename="../ui/tracking/gaze_calibration_page.cc" line="162"/>
        <source>Collecting: %1 frames on known targets</source>
        <translation>Collecte : %1 images sur des cibles connues</translation>
    </message>
    <message>
        <location filename="../ui/tracking/gaze_calibration_page.cc" line="173"/>
        <source>Too few frames after the robot&apos;s remarks (%1): is the face tracked, and does the participant turn to the robot? Collect again, for longer.</source>
        <translation>Trop peu d&apos;images après les remarques du robot (%1) : le visage est-il suivi, et le participant se tourne-t-il vers le robot ? Collectez de nouveau, plus longtemps.</translation>
    </message>
    <message>
        <location filename="../ui/tracking/gaze_calibration_page.cc" line="176"/>
        <source>Too few frames on known targets (%1): is the face tracked? Collect again.</source>
        <translation>Trop peu d’images sur des cibles connues (%1) : le visage est-il suivi ? Collectez à nouveau.</translation>
    </message>
    <message>
        <location filename="../ui/tracking/gaze_calibration_page.cc" line="193"/>
        <source>Computed from %1 frames. Save to apply it to the live gaze.</source>
        <translation>Calculé sur %1 images. Enregistrez pour l’appliquer au regard en direct.</translation>
    </message>
    <message>
        <location filename="../ui/tracking/gaze_calibration_page.cc" line="194"/>
        <source>Median error on the last 40% (%1 frames): %2° before, %3° after (%4 on the first 60%: bias pan %5°, tilt %6°, %7 inliers).</source>
        <translation>Erreur médiane sur les derniers 40 % (%1 images) : %2° avant, %3° après (%4 sur les premiers 60 % : biais en lacet %5°, en tangage %6°, %7 conservées).</translation>
    </message>
    <message>
        <location filename="../ui/tracking/gaze_calibration_page.cc" line="195"/>
        <source>Error on the last 40% (%1 frames): %2° before, %3° after (%4 on the first 60%: bias pan %5°, tilt %6°, %7 inliers).</source>
        <translation>Erreur sur les derniers 40 % (%1 images) : %2° avant, %3° après (%4 sur les premiers 60 % : biais en lacet %5°, en tangage %6°, %7 conservées).</translation>
    </message>
    <message>
        <location filename="../ui/tracking/gaze_calibration_page.cc" line="196"/>
        <source>Profile (all frames): bias pan %8°, tilt %9°; gain pan %10, tilt %11.</source>
        <translation>Profil (toutes les images) : biais en lacet %8°, en tangage %9° ; gain en lacet %10, en tangage %11.</translation>
    </message>
    <message>
        <location filename="../ui/tracking/gaze_calibration_page.cc" line="210"/>
        <source>Where the head pose stands in for the eyes, the head covers %1 of a gaze shift in pan and %2 in tilt (the head-to-gaze model, %3 of %4 frames).</source>
        <translation>Là où la pose de la tête remplace les yeux, la tête couvre %1 d’un déplacement du regard en lacet et %2 en tangage (le modèle tête-regard, %3 images sur %4).</translation>
    </message>
    <message>
        <location filename="../ui/tracking/gaze_calibration_page.cc" line="216"/>
        <source>No head-to-gaze model (too few frames): where the head pose stands in, its axis is the gaze.</source>
        <translation>Pas de modèle tête-regard (trop peu d’images) : là où la pose de la tête remplace les yeux, son axe est le regard.</translation>
    </message>
    <message>
        <location filename="../ui/tracking/gaze_calibration_page.cc" line="222"/>
        <source>Not saved: the participant ID is letters, digits, &apos;-&apos; and &apos;_&apos; (a pseudonym, never a name).</source>
        <translation>Non enregistré : l’identifiant du participant est fait de lettres, de chiffres, de « - » et de « _ » (un pseudonyme, jamais un nom).</translation>
    </message>
    <message>
        <location filename="../ui/tracking/gaze_calibration_page.cc" line="231"/>
        <source>Not saved: %1</source>
        <translation>Non enregistré : %1</translation>
    </message>
    <message>
        <location filename="../ui/tracking/gaze_calibration_page.cc" line="237"/>
        <source>Saved to %1 and applied to the live gaze.</source>
        <translation>Enregistré dans %1 et appliqué au regard en direct.</translation>
    </message>
</context>
<context>
    <name>gazelab::GazePanel</name>
    <message>
        <location filename="../ui/tracking/gaze_panel.cc" line="17"/>
        <source>Gaze: waiting for the tracker</source>
        <translation>Regard : en attente du suivi</translation>
    </message>
    <message>
        <location filename="../ui/tracking/gaze_panel.cc" line="30"/>
        <source>Gaze error against the target looked at (deg)</source>
        <translation>Erreur du regard par rapport à la cible regardée (°)</translation>
    </message>
    <message>
        <location filename="../ui/tracking/gaze_panel.cc" line="34"/>
        <source>lab time (s)</source>
        <translation>temps du labo (s)</translation>
    </message>
    <message>
        <location filename="../ui/tracking/gaze_panel.cc" line="37"/>
        <source>error (deg)</source>
        <translation>erreur (°)</translation>
    </message>
    <message>
        <location filename="../ui/tracking/gaze_panel.cc" line="72"/>
        <source>No gaze: %1</source>
        <translation>Pas de regard : %1</translation>
    </message>
    <message>
        <location filename="../ui/tracking/gaze_panel.cc" line="74"/>
        <source>Gaze from the %1 (%2 camera), confidence %3; looking at: %4</source>
        <translation>Regard par %1 (caméra %2), confiance %3 ; regarde : %4</translation>
    </message>
    <message>
        <location filename="../ui/tracking/gaze_panel.cc" line="75"/>
        <source>eyes</source>
        <translation>les yeux</translation>
    </message>
    <message>
        <location filename="../ui/tracking/gaze_panel.cc" line="75"/>
        <source>head pose</source>
        <translation>la pose de la tête</translation>
    </message>
    <message>
        <location filename="../ui/tracking/gaze_panel.cc" line="78"/>
        <source>nothing within tau</source>
        <translation>rien sous tau</translation>
    </message>
    <message>
        <location filename="../ui/tracking/gaze_panel.cc" line="80"/>
        <source>Head pose: the Kinect lost the eyes; moved by the active head&apos;s stereo pair</source>
        <translation>Pose de la tête : la Kinect a perdu les yeux ; déplacée par la paire stéréo de la tête active</translation>
    </message>
    <message>
        <location filename="../ui/tracking/gaze_panel.cc" line="83"/>
        <source>Target: %1 · mean error over %2 s: %3 · tracker %4 ms per frame</source>
        <translation>Cible : %1 · erreur moyenne sur %2 s : %3 · suivi %4 ms par image</translation>
    </message>
    <message>
        <location filename="../ui/tracking/gaze_panel.cc" line="84"/>
        <source>(in flight)</source>
        <translation>(en mouvement)</translation>
    </message>
    <message>
        <location filename="../ui/tracking/gaze_panel.cc" line="91"/>
        <source>%1: calibrate the Kinect (Calibrate ▸ 2) for an accurate gaze.</source>
        <translation>%1 : étalonnez la Kinect (Calibrage ▸ 2) pour un regard précis.</translation>
    </message>
</context>
<context>
    <name>gazelab::HeadPanel</name>
    <message>
        <location filename="../ui/lab/head_panel.cc" line="21"/>
        <source>Driven by: nobody yet</source>
        <translation>Piloté par : personne pour l&apos;instant</translation>
    </message>
    <message>
        <location filename="../ui/lab/head_panel.cc" line="33"/>
        <source>Pan</source>
        <translation>Panoramique</translation>
    </message>
    <message>
        <location filename="../ui/lab/head_panel.cc" line="33"/>
        <source>Tilt</source>
        <translation>Inclinaison</translation>
    </message>
    <message>
        <location filename="../ui/lab/head_panel.cc" line="33"/>
        <source>Left vergence</source>
        <translation>Vergence gauche</translation>
    </message>
    <message>
        <location filename="../ui/lab/head_panel.cc" line="33"/>
        <source>Right vergence</source>
        <translation>Vergence droite</translation>
    </message>
    <message>
        <location filename="../ui/lab/head_panel.cc" line="43"/>
        <source>Hold to turn the joint at %1 deg/s (within its limits)</source>
        <translation>Maintenir pour tourner l&apos;articulation à %1 °/s (dans ses limites)</translation>
    </message>
    <message>
        <location filename="../ui/lab/head_panel.cc" line="57"/>
        <source>Left lens</source>
        <translation>Objectif gauche</translation>
    </message>
    <message>
        <location filename="../ui/lab/head_panel.cc" line="57"/>
        <source>Right lens</source>
        <translation>Objectif droit</translation>
    </message>
    <message>
        <location filename="../ui/lab/head_panel.cc" line="67"/>
        <source>Stop all motors (Esc)</source>
        <translation>Arrêter tous les moteurs (Échap)</translation>
    </message>
    <message>
        <location filename="../ui/lab/head_panel.cc" line="70"/>
        <source>Re-arm</source>
        <translation>Réarmer</translation>
    </message>
    <message>
        <location filename="../ui/lab/head_panel.cc" line="79"/>
        <source>The face&apos;s distance</source>
        <translation>Distance du visage</translation>
    </message>
    <message>
        <location filename="../ui/lab/head_panel.cc" line="79"/>
        <source>m</source>
        <translation>m</translation>
    </message>
    <message>
        <location filename="../ui/lab/head_panel.cc" line="79"/>
        <source>distance</source>
        <translation>distance</translation>
    </message>
    <message>
        <location filename="../ui/lab/head_panel.cc" line="80"/>
        <source>Zoom, left (blue) and right (green)</source>
        <translation>Zoom, gauche (bleu) et droit (vert)</translation>
    </message>
    <message>
        <location filename="../ui/lab/head_panel.cc" line="80"/>
        <source>0 wide .. 1 tele</source>
        <translation>0 grand angle .. 1 télé</translation>
    </message>
    <message>
        <location filename="../ui/lab/head_panel.cc" line="80"/>
        <source>left</source>
        <translation>gauche</translation>
    </message>
    <message>
        <location filename="../ui/lab/head_panel.cc" line="80"/>
        <source>right</source>
        <translation>droit</translation>
    </message>
    <message>
        <location filename="../ui/lab/head_panel.cc" line="81"/>
        <source>Vergence</source>
        <translation>Vergence</translation>
    </message>
    <message>
        <location filename="../ui/lab/head_panel.cc" line="81"/>
        <source>deg</source>
        <translation>°</translation>
    </message>
    <message>
        <location filename="../ui/lab/head_panel.cc" line="81"/>
        <source>vergence</source>
        <translation>vergence</translation>
    </message>
    <message>
        <location filename="../ui/lab/head_panel.cc" line="140"/>
        <source>zoom %1, focus %2</source>
        <translation>zoom %1, mise au point %2</translation>
    </message>
    <message>
        <location filename="../ui/lab/head_panel.cc" line="143"/>
        <source>Stopped by the operator: re-arm to move again</source>
        <translation>Arrêté par l&apos;opérateur : réarmer pour bouger de nouveau</translation>
    </message>
    <message>
        <location filename="../ui/lab/head_panel.cc" line="144"/>
        <source>Held (a fault or a stop): re-arm to move again</source>
        <translation>Bloqué (un défaut ou un arrêt) : réarmer pour bouger de nouveau</translation>
    </message>
    <message>
        <location filename="../ui/lab/head_panel.cc" line="145"/>
        <source>Driven by: the operator&apos;s jog</source>
        <translation>Piloté par : la commande manuelle de l&apos;opérateur</translation>
    </message>
    <message>
        <location filename="../ui/lab/head_panel.cc" line="148"/>
        <source>Driven by: the gaze tracker</source>
        <translation>Piloté par : le suivi du regard</translation>
    </message>
    <message>
        <location filename="../ui/lab/head_panel.cc" line="149"/>
        <source>Driven by: the skin-colour follower</source>
        <translation>Piloté par : le suivi de la couleur de peau</translation>
    </message>
    <message>
        <location filename="../ui/lab/head_panel.cc" line="150"/>
        <source>Driven by: nobody (no face)</source>
        <translation>Piloté par : personne (aucun visage)</translation>
    </message>
    <message>
        <location filename="../ui/lab/head_panel.cc" line="152"/>
        <source> (halted: no frames)</source>
        <translation> (immobilisée : aucune image)</translation>
    </message>
    <message>
        <location filename="../ui/lab/head_panel.cc" line="154"/>
        <source>Driven by: nobody (the face following is off)</source>
        <translation>Piloté par : personne (le suivi du visage est désactivé)</translation>
    </message>
</context>
<context>
    <name>gazelab::MainWindow</name>
    <message>
        <location filename="../ui/main_window.cc" line="55"/>
        <source>GazeLab — %1</source>
        <translation>GazeLab — %1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="70"/>
        <source>Kinect colour: waiting for frames</source>
        <translation>Kinect couleur : en attente d&apos;images</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="71"/>
        <source>Kinect depth: waiting for frames</source>
        <translation>Kinect profondeur : en attente d&apos;images</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="72"/>
        <source>Active head, left camera</source>
        <translation>Tête active, caméra gauche</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="73"/>
        <source>Active head, right camera</source>
        <translation>Tête active, caméra droite</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="74"/>
        <source>Baxter&apos;s head camera</source>
        <translation>Caméra de tête de Baxter</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="75"/>
        <source>&amp;File</source>
        <translation>&amp;Fichier</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="76"/>
        <source>&amp;Reload lab</source>
        <translation>&amp;Recharger le laboratoire</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="78"/>
        <source>&amp;Quit</source>
        <translation>&amp;Quitter</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="80"/>
        <source>&amp;View</source>
        <translation>&amp;Affichage</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="82"/>
        <source>Kinect colour</source>
        <translation>Kinect couleur</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="83"/>
        <source>Kinect depth</source>
        <translation>Kinect profondeur</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="84"/>
        <source>Active head left</source>
        <translation>Tête active, gauche</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="85"/>
        <source>Active head right</source>
        <translation>Tête active, droite</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="86"/>
        <source>Baxter head camera</source>
        <translation>Caméra de tête de Baxter</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="91"/>
        <source>Kinect factory calibration</source>
        <translation>Étalonnage d’usine de la Kinect</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="97"/>
        <source>RGB-D calibration %1 (the lab file&apos;s)</source>
        <translation>Calibration RGB-D %1 (celle du fichier de laboratoire)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="102"/>
        <source>RGB-D calibration %1</source>
        <translation>Étalonnage RGB-D %1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="105"/>
        <source>Kinect factory calibration (%1 cannot be read: %2)</source>
        <translation>Étalonnage d’usine de la Kinect (%1 illisible : %2)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="114"/>
        <source>Gaze</source>
        <translation>Regard</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="120"/>
        <source>Device</source>
        <translation>Appareil</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="120"/>
        <source>Connected</source>
        <translation>Connecté</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="120"/>
        <source>Fault</source>
        <translation>Défaut</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="120"/>
        <source>Backend</source>
        <translation>Pilote</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="120"/>
        <source>Rate (Hz)</source>
        <translation>Fréquence (Hz)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="125"/>
        <source>Re-arm the head</source>
        <translation>Réarmer la tête</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="126"/>
        <source>The active head is held after a fault or a stop: let it move again</source>
        <translation>La tête active est retenue après une panne ou un arrêt : la laisser bouger de nouveau</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="134"/>
        <source>Devices</source>
        <translation>Appareils</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="140"/>
        <source>Active head</source>
        <translation>Tête active</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="147"/>
        <source>Safety</source>
        <translation>Sécurité</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="150"/>
        <source>Stop all motors (Esc)</source>
        <translation>Arrêter tous les moteurs (Échap)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="152"/>
        <source>Halts the active head and the robot at once; the head stays held until it is re-armed</source>
        <translation>Arrête aussitôt la tête active et le robot ; la tête reste bloquée jusqu&apos;à ce qu&apos;elle soit réarmée</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="156"/>
        <source>Re-arm</source>
        <translation>Réarmer</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="166"/>
        <source>Experiment</source>
        <translation>Expérience</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="181"/>
        <source>No gaze profile for %1: the live gaze is not corrected.</source>
        <translation>Aucun profil de regard pour %1 : le regard en direct n&apos;est pas corrigé.</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="185"/>
        <source>Gaze profile %1 applied to the live gaze.</source>
        <translation>Profil de regard %1 appliqué au regard en direct.</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="187"/>
        <source>The gaze profile %1 cannot be read (%2): the live gaze is not corrected.</source>
        <translation>Le profil de regard %1 est illisible (%2) : le regard en direct n&apos;est pas corrigé.</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="200"/>
        <source>&amp;Experiment</source>
        <translation>&amp;Expérience</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="201"/>
        <source>&amp;Run a protocol…</source>
        <translation>&amp;Lancer un protocole…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="206"/>
        <source>&amp;Attention in head-pose tracks…</source>
        <translation>&amp;Attention dans des pistes de pose de tête…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="207"/>
        <source>&amp;Calibrate</source>
        <translation>&amp;Calibrage</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="209"/>
        <source>1. Camera intrinsics: Kinect colour…</source>
        <translation>1. Paramètres intrinsèques : Kinect couleur…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="210"/>
        <source>2. Kinect colour and depth (RGB-D)…</source>
        <translation>2. Kinect couleur et profondeur (RGB-D)…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="211"/>
        <source>3. Robot–camera (marker on Baxter&apos;s hand)…</source>
        <translation>3. Robot–caméra (marqueur sur la main de Baxter)…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="212"/>
        <source>Camera intrinsics: active head left…</source>
        <translation>Paramètres intrinsèques : tête active, gauche…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="213"/>
        <source>Camera intrinsics: active head right…</source>
        <translation>Paramètres intrinsèques : tête active, droite…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="214"/>
        <source>Active head stereo pair…</source>
        <translation>Paire stéréo de la tête active…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="215"/>
        <source>Active head zoom-lens tables…</source>
        <translation>Tables de zoom de la tête active…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="218"/>
        <source>&amp;Participant</source>
        <translation>&amp;Participant</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="219"/>
        <source>&amp;Gaze calibration…</source>
        <translation>Étalonnage du &amp;regard…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="220"/>
        <source>&amp;Settings</source>
        <translation>&amp;Réglages</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="221"/>
        <source>&amp;Language</source>
        <translation>&amp;Langue</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="223"/>
        <source>System default</source>
        <translation>Langue du système</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="233"/>
        <source>Language</source>
        <translation>Langue</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="233"/>
        <source>The new language takes effect the next time GazeLab starts.</source>
        <translation>La nouvelle langue prendra effet au prochain démarrage de GazeLab.</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="236"/>
        <source>&amp;Attention model</source>
        <translation>Modèle d’&amp;attention</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="245"/>
        <source>Baseline (fixed reference)</source>
        <translation>Référence (direction fixe)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="246"/>
        <source>G1 (the reference follows the body)</source>
        <translation>G1 (la référence suit le corps)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="247"/>
        <source>G2 (G1 with the midline effect)</source>
        <translation>G2 (G1 avec l’effet de ligne médiane)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="248"/>
        <source>G3 (G1 with gaze shifts)</source>
        <translation>G3 (G1 avec les changements de regard)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="257"/>
        <source>Use the eyes where they are read</source>
        <translation>Utiliser les yeux quand ils sont lus</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="270"/>
        <source>&amp;Help</source>
        <translation>&amp;Aide</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="271"/>
        <source>&amp;About GazeLab</source>
        <translation>À &amp;propos de GazeLab</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="272"/>
        <source>About GazeLab</source>
        <translation>À propos de GazeLab</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="273"/>
        <source>GazeLab: a workstation for gaze experiments in human-robot interaction.
Running on the simulated lab.</source>
        <translation>GazeLab : un poste de travail pour les expériences de regard en interaction humain-robot.
Fonctionne sur le laboratoire simulé.</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="282"/>
        <source>Lab %1: Kinect %2, robot %3, active head %4</source>
        <translation>Laboratoire %1 : Kinect %2, robot %3, tête active %4</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="280"/>
        <source>Simulated lab, seed %1</source>
        <translation>Laboratoire simulé, graine %1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="305"/>
        <source>Every motor stopped: the head stays held until it is re-armed.</source>
        <translation>Tous les moteurs sont arrêtés : la tête reste bloquée jusqu&apos;à ce qu&apos;elle soit réarmée.</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="328"/>
        <source>Robot–camera</source>
        <translation>Robot–caméra</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="335"/>
        <source>Calibrate the Kinect&apos;s colour camera first (Calibrate ▸ 1 or 2).</source>
        <translation>Calibrez d&apos;abord la caméra couleur de la Kinect (Calibrage ▸ 1 ou 2).</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="341"/>
        <source>The colour camera&apos;s calibration cannot be read:
%1</source>
        <translation>Le calibrage de la caméra couleur ne peut pas être lu :
%1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="344"/>
        <source>Colour camera: %1</source>
        <translation>Caméra couleur : %1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="357"/>
        <source>The lab reloads from %1 when asked again (File ▸ Reload lab) once the protocol has ended.</source>
        <translation>Le laboratoire se rechargera depuis %1 si on le redemande (Fichier ▸ Recharger le laboratoire) une fois le protocole terminé.</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="398"/>
        <source>Quit</source>
        <translation>Quitter</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="398"/>
        <source>A protocol is running. Stop it (its session is kept up to now) and quit?</source>
        <translation>Un protocole est en cours. L&apos;arrêter (sa session est conservée jusqu&apos;ici) et quitter ?</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="449"/>
        <source>The head cannot move yet: %1</source>
        <translation>La tête ne peut pas encore bouger : %1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="455"/>
        <source>yes</source>
        <translation>oui</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="455"/>
        <source>no</source>
        <translation>non</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="456"/>
        <source>none</source>
        <translation>aucun</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="464"/>
        <source>lab time %1 s · frame %2 · looking at: %3</source>
        <translation>temps du labo %1 s · image %2 · regarde : %3</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="467"/>
        <source>(in flight)</source>
        <translation>(en mouvement)</translation>
    </message>
</context>
<context>
    <name>gazelab::SequencerPanel</name>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="62"/>
        <source>Participant</source>
        <translation>Participant</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="66"/>
        <source>a code such as P07, never a name</source>
        <translation>un code comme P07, jamais un nom</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="71"/>
        <source>not given</source>
        <translation>non indiqué</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="74"/>
        <location filename="../ui/experiment/sequencer_panel.cc" line="80"/>
        <source>undisclosed</source>
        <translation>non communiqué</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="74"/>
        <source>female</source>
        <translation>femme</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="74"/>
        <source>male</source>
        <translation>homme</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="74"/>
        <source>other</source>
        <translation>autre</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="76"/>
        <source>Wears glasses</source>
        <translation>Porte des lunettes</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="80"/>
        <source>right</source>
        <translation>droitier</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="80"/>
        <source>left</source>
        <translation>gaucher</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="80"/>
        <source>both</source>
        <translation>ambidextre</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="85"/>
        <source>from the ID</source>
        <translation>d&apos;après l&apos;identifiant</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="86"/>
        <source>The row of the counterbalanced orders</source>
        <translation>La ligne des ordres contrebalancés</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="87"/>
        <source>Informed consent given</source>
        <translation>Consentement éclairé donné</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="89"/>
        <source>ID</source>
        <translation>Identifiant</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="90"/>
        <source>Age</source>
        <translation>Âge</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="91"/>
        <source>Sex</source>
        <translation>Sexe</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="93"/>
        <source>Handedness</source>
        <translation>Latéralité</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="94"/>
        <source>Number</source>
        <translation>Numéro</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="98"/>
        <location filename="../ui/experiment/sequencer_panel.cc" line="125"/>
        <source>Protocol</source>
        <translation>Protocole</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="111"/>
        <source> (cannot be read)</source>
        <translation> (illisible)</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="115"/>
        <source>Other file…</source>
        <translation>Autre fichier…</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="117"/>
        <source>Protocol file</source>
        <translation>Fichier de protocole</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="117"/>
        <source>Protocols (*.protocol)</source>
        <translation>Protocoles (*.protocol)</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="129"/>
        <source>the participant&apos;s number</source>
        <translation>le numéro du participant</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="130"/>
        <source>The randomisation seed (random points, random orders) and the simulated lab&apos;s</source>
        <translation>La graine du tirage (points et ordres aléatoires) et celle du laboratoire simulé</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="131"/>
        <source>Seed</source>
        <translation>Graine</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="135"/>
        <source>Sessions in</source>
        <translation>Sessions dans</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="136"/>
        <source>Record the head&apos;s cameras</source>
        <translation>Enregistrer les caméras de la tête</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="137"/>
        <source>Record the active head&apos;s two cameras too (slower than the Kinect alone)</source>
        <translation>Enregistrer aussi les deux caméras de la tête active (plus lent que la Kinect seule)</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="140"/>
        <source>Fast (not real time)</source>
        <translation>Rapide (pas en temps réel)</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="141"/>
        <source>As fast as the simulated lab runs, not paced to the wall clock</source>
        <translation>Aussi vite que tourne le laboratoire simulé, sans suivre l&apos;horloge murale</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="146"/>
        <source>Start the protocol</source>
        <translation>Lancer le protocole</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="199"/>
        <source>Next (Space)</source>
        <translation>Suivant (Espace)</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="200"/>
        <source>Stop (Esc)</source>
        <translation>Arrêt (Échap)</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="201"/>
        <source>Pause (P)</source>
        <translation>Pause (P)</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="256"/>
        <source>The participant cannot start a session: %1</source>
        <translation>Le participant ne peut pas commencer de session : %1</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="261"/>
        <source>No protocol file is chosen (%1 holds none).</source>
        <translation>Aucun fichier de protocole choisi (%1 n&apos;en contient aucun).</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="272"/>
        <source>The protocol is refused:
%1</source>
        <translation>Le protocole est refusé :
%1</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="277"/>
        <source>The sessions folder %1 cannot be made.</source>
        <translation>Le dossier des sessions %1 ne peut pas être créé.</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="306"/>
        <source>%1 for %2, seed %3, into %4</source>
        <translation>%1 pour %2, graine %3, dans %4</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="349"/>
        <source>Paused: the robot is stopped. Resume (P) starts this step again.</source>
        <translation>En pause : le robot est arrêté. Reprendre (P) recommence cette étape.</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="352"/>
        <source> (%1 s)</source>
        <translation> (%1 s)</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="354"/>
        <source>Running: %1</source>
        <translation>En cours : %1</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="356"/>
        <source>Fixation on %1: press Space when the participant has held it</source>
        <translation>Fixation sur %1 : appuyez sur Espace quand le participant l&apos;a tenue</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="357"/>
        <source>The participant answers: press Space when they have finished</source>
        <translation>Le participant répond : appuyez sur Espace quand il a fini</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="358"/>
        <source>Walking to %1: press Space when the participant has arrived</source>
        <translation>Marche vers %1 : appuyez sur Espace quand le participant est arrivé</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="361"/>
        <source>%1 on %2</source>
        <translation>%1 sur %2</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="362"/>
        <source>Place the objects: %1; then press Space</source>
        <translation>Placez les objets : %1 ; puis appuyez sur Espace</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="364"/>
        <source>Waiting for the operator</source>
        <translation>En attente de l&apos;opérateur</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="364"/>
        <source>: press Space</source>
        <translation> : appuyez sur Espace</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="368"/>
        <source>Annotate with the keys %1; Space ends the step</source>
        <translation>Annotez avec les touches %1 ; Espace termine l&apos;étape</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="388"/>
        <source>step %1 of %2 · %3 s · total %4 s · %5 frames</source>
        <translation>étape %1 sur %2 · %3 s · total %4 s · %5 images</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="406"/>
        <source>The robot&apos;s sentences are spoken aloud (espeak-ng).</source>
        <translation>Les phrases du robot sont dites à voix haute (espeak-ng).</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="407"/>
        <source>The robot&apos;s sentences are not spoken aloud (espeak-ng is not installed, or the run is not in real time).</source>
        <translation>Les phrases du robot ne sont pas dites à voix haute (espeak-ng n&apos;est pas installé, ou le déroulé n&apos;est pas en temps réel).</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="417"/>
        <source>%1 finished: %2 steps, %3 frames; the session is in %4</source>
        <translation>%1 terminé : %2 étapes, %3 images ; la session est dans %4</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="423"/>
        <source>The protocol could not start: %1</source>
        <translation>Le protocole n&apos;a pas pu démarrer : %1</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="425"/>
        <source>%1 aborted at step %2 (%3); the session up to then is in %4</source>
        <translation>%1 interrompu à l&apos;étape %2 (%3) ; la session jusque-là est dans %4</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="446"/>
        <source>Attention: %1 (%2%)</source>
        <translation>Attention : %1 (%2 %)</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="448"/>
        <source>the asked target</source>
        <translation>la cible demandée</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="449"/>
        <source>not the asked target (%1)</source>
        <translation>pas la cible demandée (%1)</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="457"/>
        <source>Live gaze: none (%1)</source>
        <translation>Regard en direct : aucun (%1)</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="458"/>
        <source>Live gaze on %1</source>
        <translation>Regard en direct sur %1</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="458"/>
        <source>no target</source>
        <translation>aucune cible</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="461"/>
        <source>%1 held: accepted</source>
        <translation>%1 tenue : acceptée</translation>
    </message>
    <message>
        <location filename="../ui/experiment/sequencer_panel.cc" line="464"/>
        <source> · holding %1 for %2 s</source>
        <translation> · tient %1 depuis %2 s</translation>
    </message>
</context>
<context>
    <name>gazelab::VfoaTimeline</name>
    <message>
        <location filename="../ui/tracking/vfoa_timeline.cc" line="19"/>
        <source>Attention: waiting for the tracker</source>
        <translation>Attention : en attente du suivi</translation>
    </message>
    <message>
        <location filename="../ui/tracking/vfoa_timeline.cc" line="30"/>
        <source>Attention: %1 (%2%)</source>
        <translation>Attention : %1 (%2 %)</translation>
    </message>
    <message>
        <location filename="../ui/tracking/vfoa_timeline.cc" line="32"/>
        <source>, the asked target</source>
        <translation>, la cible demandée</translation>
    </message>
    <message>
        <location filename="../ui/tracking/vfoa_timeline.cc" line="32"/>
        <source>, not the asked target %1</source>
        <translation>, pas la cible demandée %1</translation>
    </message>
    <message>
        <location filename="../ui/tracking/vfoa_timeline.cc" line="57"/>
        <source>recognised</source>
        <translation>reconnue</translation>
    </message>
    <message>
        <location filename="../ui/tracking/vfoa_timeline.cc" line="58"/>
        <source>true (simulated lab)</source>
        <translation>vraie (laboratoire simulé)</translation>
    </message>
</context>
<context>
    <name>gazelab::VfoaTracksDialog</name>
    <message>
        <location filename="../ui/tracking/vfoa_tracks_dialog.cc" line="104"/>
        <source>…</source>
        <translation>…</translation>
    </message>
    <message>
        <location filename="../ui/tracking/vfoa_tracks_dialog.cc" line="118"/>
        <source>Attention in head-pose tracks</source>
        <translation>Attention dans des pistes de pose de tête</translation>
    </message>
    <message>
        <location filename="../ui/tracking/vfoa_tracks_dialog.cc" line="120"/>
        <source>Each person&apos;s visual focus of attention from a head-pose tracker&apos;s recording (docs/vfoa.md): TRACKS.csv (t_s,person,x,y,z,fx,fy,fz, optionally the eyes and the true focus) and TARGETS.csv (name,x,y,z).</source>
        <translation>Le foyer d’attention visuelle de chaque personne d’après l’enregistrement d’un suivi de pose de tête (docs/vfoa.md) : TRACKS.csv (t_s,person,x,y,z,fx,fy,fz, et en option les yeux et le vrai foyer) et TARGETS.csv (name,x,y,z).</translation>
    </message>
    <message>
        <location filename="../ui/tracking/vfoa_tracks_dialog.cc" line="126"/>
        <location filename="../ui/tracking/vfoa_tracks_dialog.cc" line="182"/>
        <source>CSV files (*.csv)</source>
        <translation>Fichiers CSV (*.csv)</translation>
    </message>
    <message>
        <location filename="../ui/tracking/vfoa_tracks_dialog.cc" line="127"/>
        <source>Tracks</source>
        <translation>Pistes</translation>
    </message>
    <message>
        <location filename="../ui/tracking/vfoa_tracks_dialog.cc" line="128"/>
        <source>Targets</source>
        <translation>Cibles</translation>
    </message>
    <message>
        <location filename="../ui/tracking/vfoa_tracks_dialog.cc" line="129"/>
        <source>True focus (optional)</source>
        <translation>Vrai foyer (facultatif)</translation>
    </message>
    <message>
        <location filename="../ui/tracking/vfoa_tracks_dialog.cc" line="130"/>
        <source>Who speaks to whom (optional)</source>
        <translation>Qui parle à qui (facultatif)</translation>
    </message>
    <message>
        <location filename="../ui/tracking/vfoa_tracks_dialog.cc" line="131"/>
        <source>Another recording&apos;s labels (optional)</source>
        <translation>Étiquettes d’un autre enregistrement (facultatif)</translation>
    </message>
    <message>
        <location filename="../ui/tracking/vfoa_tracks_dialog.cc" line="132"/>
        <source>Its speech (optional)</source>
        <translation>Sa parole (facultatif)</translation>
    </message>
    <message>
        <location filename="../ui/tracking/vfoa_tracks_dialog.cc" line="135"/>
        <source>Lab frame (z up)</source>
        <translation>Repère du labo (z vers le haut)</translation>
    </message>
    <message>
        <location filename="../ui/tracking/vfoa_tracks_dialog.cc" line="136"/>
        <source>Camera frame (x right, y down, z forward)</source>
        <translation>Repère caméra (x à droite, y vers le bas, z vers l’avant)</translation>
    </message>
    <message>
        <location filename="../ui/tracking/vfoa_tracks_dialog.cc" line="137"/>
        <source>Frame</source>
        <translation>Repère</translation>
    </message>
    <message>
        <location filename="../ui/tracking/vfoa_tracks_dialog.cc" line="142"/>
        <source>Model</source>
        <translation>Modèle</translation>
    </message>
    <message>
        <location filename="../ui/tracking/vfoa_tracks_dialog.cc" line="144"/>
        <source>People together</source>
        <translation>Personnes ensemble</translation>
    </message>
    <message>
        <location filename="../ui/tracking/vfoa_tracks_dialog.cc" line="147"/>
        <source>Online (as live)</source>
        <translation>En ligne (comme en direct)</translation>
    </message>
    <message>
        <location filename="../ui/tracking/vfoa_tracks_dialog.cc" line="149"/>
        <source>Use the eyes</source>
        <translation>Utiliser les yeux</translation>
    </message>
    <message>
        <location filename="../ui/tracking/vfoa_tracks_dialog.cc" line="155"/>
        <source>Decoding</source>
        <translation>Décodage</translation>
    </message>
    <message>
        <location filename="../ui/tracking/vfoa_tracks_dialog.cc" line="163"/>
        <source>Pick the tracks and the targets, then Decode.</source>
        <translation>Choisissez les pistes et les cibles, puis Décoder.</translation>
    </message>
    <message>
        <location filename="../ui/tracking/vfoa_tracks_dialog.cc" line="169"/>
        <source>Decode</source>
        <translation>Décoder</translation>
    </message>
    <message>
        <location filename="../ui/tracking/vfoa_tracks_dialog.cc" line="171"/>
        <source>Save labels…</source>
        <translation>Enregistrer les étiquettes…</translation>
    </message>
    <message>
        <location filename="../ui/tracking/vfoa_tracks_dialog.cc" line="174"/>
        <source>Close</source>
        <translation>Fermer</translation>
    </message>
    <message>
        <location filename="../ui/tracking/vfoa_tracks_dialog.cc" line="182"/>
        <source>Save labels</source>
        <translation>Enregistrer les étiquettes</translation>
    </message>
    <message>
        <location filename="../ui/tracking/vfoa_tracks_dialog.cc" line="204"/>
        <source>Pick the tracks and the targets first.</source>
        <translation>Choisissez d’abord les pistes et les cibles.</translation>
    </message>
    <message>
        <location filename="../ui/tracking/vfoa_tracks_dialog.cc" line="210"/>
        <source>%1 has no eye columns (gx,gy,gz,gaze_conf)</source>
        <translation>%1 n’a pas de colonnes des yeux (gx,gy,gz,gaze_conf)</translation>
    </message>
    <message>
        <location filename="../ui/tracking/vfoa_tracks_dialog.cc" line="217"/>
        <source>The conversation&apos;s table is learned from another recording: pick its labels and its speech too.</source>
        <translation>La table de la conversation s’apprend sur un autre enregistrement : choisissez aussi ses étiquettes et sa parole.</translation>
    </message>
    <message>
        <location filename="../ui/tracking/vfoa_tracks_dialog.cc" line="224"/>
        <source>%1 rows, %2 people, %3 fixed targets: %4%5%6.</source>
        <translation>%1 lignes, %2 personnes, %3 cibles fixes : %4%5%6.</translation>
    </message>
    <message>
        <location filename="../ui/tracking/vfoa_tracks_dialog.cc" line="229"/>
        <source>, people together</source>
        <translation>, personnes ensemble</translation>
    </message>
    <message>
        <location filename="../ui/tracking/vfoa_tracks_dialog.cc" line="230"/>
        <source>, with the conversation</source>
        <translation>, avec la conversation</translation>
    </message>
    <message>
        <location filename="../ui/tracking/vfoa_tracks_dialog.cc" line="238"/>
        <source>Recognition rate %1% (%2).</source>
        <translation>Taux de reconnaissance %1 % (%2).</translation>
    </message>
    <message>
        <location filename="../ui/tracking/vfoa_tracks_dialog.cc" line="246"/>
        <source>Not decoded: %1</source>
        <translation>Non décodé : %1</translation>
    </message>
    <message>
        <location filename="../ui/tracking/vfoa_tracks_dialog.cc" line="255"/>
        <source>Saved the labels to %1.</source>
        <translation>Étiquettes enregistrées dans %1.</translation>
    </message>
    <message>
        <location filename="../ui/tracking/vfoa_tracks_dialog.cc" line="258"/>
        <source>Not saved: %1</source>
        <translation>Non enregistré : %1</translation>
    </message>
</context>
<context>
    <name>gazelab::VfoaTracksView</name>
    <message>
        <location filename="../ui/tracking/vfoa_tracks_dialog.cc" line="61"/>
        <source>Decode a recording to see each person&apos;s focus</source>
        <translation>Décodez un enregistrement pour voir le foyer de chaque personne</translation>
    </message>
    <message>
        <location filename="../ui/tracking/vfoa_tracks_dialog.cc" line="81"/>
        <source>true</source>
        <translation>vrai</translation>
    </message>
</context>
<context>
    <name>gazelab::WizardTexts</name>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="163"/>
        <source>Pose set done: %1 captured, %2 without the marker in view.</source>
        <translation>Série de poses terminée : %1 saisies, %2 sans le marqueur en vue.</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="164"/>
        <source>looking for the marker</source>
        <translation>recherche du marqueur</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="165"/>
        <source>moving</source>
        <translation>en mouvement</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="166"/>
        <source>next pose</source>
        <translation>pose suivante</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="167"/>
        <source>Pose %1 of %2: %3. %4 captured, %5 without the marker in view.</source>
        <translation>Pose %1 sur %2 : %3. %4 saisies, %5 sans le marqueur en vue.</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="286"/>
        <source>Focus table for %1 m: focus = %2 %3 zoom. </source>
        <translation>Table de mise au point pour %1 m : mise au point = %2 %3 zoom. </translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="288"/>
        <source>No focus table (%1): the nominal focus law is used. </source>
        <translation>Pas de table de mise au point (%1) : la loi de mise au point nominale est utilisée. </translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="289"/>
        <source>All lens settings done (%1 skipped).</source>
        <translation>Tous les réglages de l&apos;objectif sont faits (%1 sautés).</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="290"/>
        <source>Pointing the head to the open side of the lab.</source>
        <translation>La tête se tourne vers le côté ouvert du laboratoire.</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="292"/>
        <source>Focus sweep %1 of %2 (zoom %3): hold the board square-on, %4 m from the camera.</source>
        <translation>Balayage de mise au point %1 sur %2 (zoom %3) : tenez la mire de face, à %4 m de la caméra.</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="294"/>
        <source>Lens setting %1 of %2 (zoom %3): %4 of %5 views</source>
        <translation>Réglage d&apos;objectif %1 sur %2 (zoom %3) : %4 vues sur %5</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="404"/>
        <source>Setting the head up: straight ahead, verging, wide zoom.</source>
        <translation>Mise en place de la tête : droit devant, convergence, zoom large.</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="405"/>
        <source>%1 of %2 views: a view is taken when the board is held still at a new place in both cameras.</source>
        <translation>%1 vues sur %2 : une vue est prise quand la mire est tenue immobile à un nouvel endroit dans les deux caméras.</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="436"/>
        <source>Kinect colour</source>
        <translation>Kinect couleur</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="437"/>
        <source>Kinect IR</source>
        <translation>Kinect IR</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="438"/>
        <source>Active head, left camera</source>
        <translation>Tête active, caméra gauche</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="439"/>
        <source>Active head, right camera</source>
        <translation>Tête active, caméra droite</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="447"/>
        <source>Camera intrinsics: %1</source>
        <translation>Paramètres intrinsèques : %1</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="448"/>
        <source>Hold the 9x6 board (40 mm squares) in front of the camera: near and far, in every part of the image, tilted left, right, up and down. Press Space to capture a view when the corners are drawn. Every fifth view is held out of the fit to check it.</source>
        <translation>Tenez la mire 9x6 (carrés de 40 mm) devant la caméra : près et loin, dans chaque partie de l&apos;image, inclinée à gauche, à droite, vers le haut et vers le bas. Appuyez sur Espace pour saisir une vue quand les coins sont dessinés. Une vue sur cinq est tenue hors de l&apos;ajustement pour le vérifier.</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="462"/>
        <location filename="../ui/calibration/wizard_specs.cc" line="688"/>
        <source>Iteration %1, cost %2</source>
        <translation>Itération %1, coût %2</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="469"/>
        <source>RMS %1 px over %2 views

</source>
        <translation>RMS %1 px sur %2 vues

</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="469"/>
        <source>camera</source>
        <translation>caméra</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="470"/>
        <source>
one sigma: fx %1, fy %2, cx %3, cy %4 px</source>
        <translation>
un écart-type : fx %1, fy %2, cx %3, cy %4 px</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="484"/>
        <source>Kinect colour and depth (RGB-D)</source>
        <translation>Kinect couleur et profondeur (RGB-D)</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="485"/>
        <source>Hold the board in front of the Kinect at 0.5-1 m, tilted in every direction, so that the depth camera sees its plane. Press Space to capture: the colour image, the raw disparity and the IR image (projector covered) are taken together.</source>
        <translation>Tenez la mire devant la Kinect à 0,5-1 m, inclinée dans toutes les directions, pour que la caméra de profondeur voie son plan. Appuyez sur Espace pour saisir : l&apos;image couleur, la disparité brute et l&apos;image IR (projecteur couvert) sont prises ensemble.</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="512"/>
        <source>Round %1 (at most %2), cost %3</source>
        <translation>Tour %1 (au plus %2), coût %3</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="518"/>
        <source>colour RMS %1 px, IR RMS %2 px over %3 views

</source>
        <translation>RMS couleur %1 px, RMS IR %2 px sur %3 vues

</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="519"/>
        <source>colour</source>
        <translation>couleur</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="519"/>
        <source>depth</source>
        <translation>profondeur</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="519"/>
        <source>c&lt;-d</source>
        <translation>c&lt;-p</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="520"/>
        <source>
disparity: c0 %1  c1 %2  alpha1 %3
residual %4 with Ddelta, %5 without (disparity units)</source>
        <translation>
disparité : c0 %1  c1 %2  alpha1 %3
résidu %4 avec Ddelta, %5 sans (unités de disparité)</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="537"/>
        <source>Robot–camera (marker on Baxter&apos;s hand)</source>
        <translation>Robot–caméra (marqueur sur la main de Baxter)</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="538"/>
        <source>Baxter moves its hands through a pose set planned in front of the Kinect; at each pose the marker (3x3 corners, 15 mm squares) is found and the hand&apos;s pose read. Keep clear of the arms. Every fifth pose is held out of the fit.</source>
        <translation>Baxter mène ses mains par une série de poses planifiées devant la Kinect ; à chaque pose le marqueur (3x3 coins, carrés de 15 mm) est trouvé et la pose de la main lue. Tenez-vous à l&apos;écart des bras. Une pose sur cinq est tenue hors de l&apos;ajustement.</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="561"/>
        <source>Fitting the robot&apos;s base and the marker&apos;s mount…</source>
        <translation>Ajustement de la base du robot et de la fixation du marqueur…</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="581"/>
        <source>Held-out check: the marker&apos;s centre lands %1 px from where it was seen, over %2 poses kept out of the fit.</source>
        <translation>Contrôle hors ajustement : le centre du marqueur tombe à %1 px de là où il a été vu, sur %2 poses tenues hors de l&apos;ajustement.</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="585"/>
        <source>RMS %1 px over %2 poses (closed form on the centres: %3 mm)

</source>
        <translation>RMS %1 px sur %2 poses (forme close sur les centres : %3 mm)

</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="586"/>
        <source>cam&lt;-base</source>
        <translation>cam&lt;-base</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="586"/>
        <source>hand&lt;-mk</source>
        <translation>main&lt;-mq</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="596"/>
        <source>Active head zoom-lens tables</source>
        <translation>Tables de zoom de la tête active</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="597"/>
        <source>The head turns to the open side of the lab and steps its left camera&apos;s zoom through %1 settings twice. First the focus table: at each zoom, hold the board (9x6, 20 mm squares) square-on and still, 1.2 m from the camera, while the focus is swept. Then, at each zoom with the table&apos;s focus, hold the board still at %2 places. Each setting is calibrated, then every intrinsic is fitted to Eq. 1.</source>
        <translation>La tête se tourne vers le côté ouvert du laboratoire et passe deux fois le zoom de sa caméra gauche par %1 réglages. D&apos;abord la table de mise au point : à chaque zoom, tenez la mire (9x6, carrés de 20 mm) de face et immobile, à 1,2 m de la caméra, pendant le balayage de la mise au point. Puis, à chaque zoom avec la mise au point de la table, tenez la mire immobile à %2 endroits. Chaque réglage est calibré, puis chaque paramètre intrinsèque est ajusté à l&apos;éq. 1.</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="623"/>
        <source>Calibrating zoom %1</source>
        <translation>Calibrage du zoom %1</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="643"/>
        <source>
Eq. 1 fit: rank %1, residual fx %2 px, ox %3 px, oy %4 px</source>
        <translation>
Ajustement de l&apos;éq. 1 : rang %1, résidu fx %2 px, ox %3 px, oy %4 px</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="645"/>
        <source>Held-out check: leaving each setting out, fx is predicted within %1% (worst).</source>
        <translation>Contrôle hors ajustement : en laissant de côté chaque réglage, fx est prédit à %1 % près (au pire).</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="649"/>
        <source>Focus table for %1 m: focus = %2 %3 zoom, %4 RMS about the line.
</source>
        <translation>Table de mise au point pour %1 m : mise au point = %2 %3 zoom, RMS %4 autour de la droite.
</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="659"/>
        <source>Active head stereo pair</source>
        <translation>Paire stéréo de la tête active</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="660"/>
        <source>The head looks straight ahead with its cameras verging and zoomed out. Hold the board (9x6, 40 mm squares) 0.7-2 m in front of it, above the table, still at one place after another: a view is taken when both cameras see it. Every fifth view is held out of the fit.</source>
        <translation>La tête regarde droit devant, caméras convergentes et zoom au plus large. Tenez la mire (9x6, carrés de 40 mm) à 0,7-2 m devant elle, au-dessus de la table, immobile à un endroit après l&apos;autre : une vue est prise quand les deux caméras la voient. Une vue sur cinq est tenue hors de l&apos;ajustement.</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="682"/>
        <source>Calibrating each camera, then the pair…</source>
        <translation>Calibrage de chaque caméra, puis de la paire…</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="703"/>
        <source>RMS %1 px over %2 pairs

</source>
        <translation>RMS %1 px sur %2 paires

</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="703"/>
        <source>left</source>
        <translation>gauche</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="704"/>
        <source>right</source>
        <translation>droite</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="704"/>
        <source>r&lt;-l</source>
        <translation>d&lt;-g</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="705"/>
        <source>
baseline %1 mm; one sigma %2 deg, %3 mm</source>
        <translation>
base %1 mm ; un écart-type %2 deg, %3 mm</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="709"/>
        <source>
vergence joints %1, %2 deg (the reference of Atienza &amp; Zelinsky Eq. 3-5)</source>
        <translation>
articulations de vergence %1, %2 deg (la référence d’Atienza &amp; Zelinsky, éq. 3-5)</translation>
    </message>
</context>
</TS>
