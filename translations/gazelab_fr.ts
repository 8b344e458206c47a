<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fr" sourcelanguage="en">
<context>
    <name>gazelab</name>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="292"/>
        <source>Kinect colour</source>
        <translation type="unfinished">Kinect couleur</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="293"/>
        <source>Kinect IR</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="294"/>
        <source>Active head, left camera</source>
        <translation type="unfinished">Tête active, caméra gauche</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="295"/>
        <source>Active head, right camera</source>
        <translation type="unfinished">Tête active, caméra droite</translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="303"/>
        <source>Camera intrinsics: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="304"/>
        <source>Hold the 9x6 board (40 mm squares) in front of the camera: near and far, in every part of the image, tilted left, right, up and down. Press Space to capture a view when the corners are drawn. Every fifth view is held out of the fit to check it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="316"/>
        <source>Iteration %1, cost %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="323"/>
        <source>RMS %1 px over %2 views

</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="323"/>
        <source>camera</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="324"/>
        <source>
one sigma: fx %1, fy %2, cx %3, cy %4 px</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="338"/>
        <source>Kinect colour and depth (RGB-D)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="339"/>
        <source>Hold the board in front of the Kinect at 0.5-1 m, tilted in every direction, so that the depth camera sees its plane. Press Space to capture: the colour image, the raw disparity and the IR image (projector covered) are taken together.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="365"/>
        <source>Round %1 of %2, cost %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="371"/>
        <source>colour RMS %1 px, IR RMS %2 px over %3 views

</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="372"/>
        <source>colour</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="372"/>
        <source>depth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="372"/>
        <source>c&lt;-d</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="373"/>
        <source>
disparity: c0 %1  c1 %2  alpha1 %3
residual %4 with Ddelta, %5 without (disparity units)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="390"/>
        <source>Robot–camera (marker on Baxter&apos;s hand)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="391"/>
        <source>Baxter moves its hands through a pose set planned in front of the Kinect; at each pose the marker (3x3 corners, 15 mm squares) is found and the hand&apos;s pose read. Keep clear of the arms. Every fifth pose is held out of the fit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="413"/>
        <source>Fitting the robot&apos;s base and the marker&apos;s mount…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="433"/>
        <source>Held-out check: the marker&apos;s centre lands %1 px from where it was seen, over %2 poses kept out of the fit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="437"/>
        <source>RMS %1 px over %2 poses (closed form on the centres: %3 mm)

</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="438"/>
        <source>cam&lt;-base</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="438"/>
        <source>hand&lt;-mk</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="448"/>
        <source>Active head zoom-lens tables</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="449"/>
        <source>The head turns to the open side of the lab and steps its left camera&apos;s zoom through %1 settings, one focus per zoom; at each, hold the board (9x6, 20 mm squares) still at %2 places. Each setting is calibrated, then every intrinsic is fitted to Eq. 1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="470"/>
        <source>Calibrating zoom %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="488"/>
        <source>
Eq. 1 fit: rank %1, residual fx %2 px, ox %3 px, oy %4 px</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="490"/>
        <source>Held-out check: leaving each setting out, fx is predicted within %1% (worst).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>gazelab::CalibrationWizard</name>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="72"/>
        <source>Capture (Space)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="74"/>
        <source>Calibrate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="85"/>
        <source>Calibrating…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="89"/>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="107"/>
        <source>File:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="111"/>
        <source>Browse…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="118"/>
        <source>Back to capture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="119"/>
        <source>Save</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="129"/>
        <source>View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="129"/>
        <source>Error (px)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="129"/>
        <source>Use</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="136"/>
        <source>Drop selected views</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="147"/>
        <source>Save the calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="147"/>
        <source>OpenCV YAML (*.yaml *.yml)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="217"/>
        <source>Board found: press Space to capture this view.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="218"/>
        <source>No board in view: hold the whole board in front of the camera.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="243"/>
        <source>view %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="261"/>
        <source>No board in view: nothing captured.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="265"/>
        <source>Captured %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="283"/>
        <source>Needs at least %1 views in the fit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="294"/>
        <source>held out</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="294"/>
        <source>fit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="330"/>
        <source>Capture at least %1 views for the fit first (%2 so far).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="337"/>
        <source>Calibrating from %1 views…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="350"/>
        <source>Cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="363"/>
        <source>The calibration did not finish: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="369"/>
        <source>Held-out check: no views were held out.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="370"/>
        <source>Held-out check: %1 px over the views kept out of the fit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="384"/>
        <source>Not saved: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/calibration_wizard.cc" line="391"/>
        <source>Saved to %1.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>gazelab::CoverageView</name>
    <message>
        <location filename="../ui/calibration/coverage_view.cc" line="18"/>
        <source>X</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/coverage_view.cc" line="18"/>
        <source>Y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/coverage_view.cc" line="18"/>
        <source>Size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/coverage_view.cc" line="18"/>
        <source>Skew</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>gazelab::MainWindow</name>
    <message>
        <location filename="../ui/main_window.cc" line="32"/>
        <source>GazeLab — %1</source>
        <translation>GazeLab — %1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="39"/>
        <source>Kinect colour: waiting for frames</source>
        <translation>Kinect couleur : en attente d&apos;images</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="40"/>
        <source>Kinect depth: waiting for frames</source>
        <translation>Kinect profondeur : en attente d&apos;images</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="41"/>
        <source>Active head, left camera</source>
        <translation>Tête active, caméra gauche</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="42"/>
        <source>Active head, right camera</source>
        <translation>Tête active, caméra droite</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="43"/>
        <source>Baxter&apos;s head camera</source>
        <translation>Caméra de tête de Baxter</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="44"/>
        <source>&amp;File</source>
        <translation>&amp;Fichier</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="45"/>
        <source>&amp;Quit</source>
        <translation>&amp;Quitter</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="47"/>
        <source>&amp;View</source>
        <translation>&amp;Affichage</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="49"/>
        <source>Kinect colour</source>
        <translation>Kinect couleur</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="50"/>
        <source>Kinect depth</source>
        <translation>Kinect profondeur</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="51"/>
        <source>Active head left</source>
        <translation>Tête active, gauche</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="52"/>
        <source>Active head right</source>
        <translation>Tête active, droite</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="53"/>
        <source>Baxter head camera</source>
        <translation>Caméra de tête de Baxter</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="56"/>
        <source>Device</source>
        <translation>Appareil</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="56"/>
        <source>Connected</source>
        <translation>Connecté</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="56"/>
        <source>Fault</source>
        <translation>Défaut</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="56"/>
        <source>Rate (Hz)</source>
        <translation>Fréquence (Hz)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="60"/>
        <source>Devices</source>
        <translation>Appareils</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="66"/>
        <source>&amp;Calibrate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="68"/>
        <source>1. Camera intrinsics: Kinect colour…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="69"/>
        <source>2. Kinect colour and depth (RGB-D)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="70"/>
        <source>3. Robot–camera (marker on Baxter&apos;s hand)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="71"/>
        <source>Camera intrinsics: active head left…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="72"/>
        <source>Camera intrinsics: active head right…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="73"/>
        <source>Active head zoom-lens tables…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="76"/>
        <source>&amp;Settings</source>
        <translation>&amp;Réglages</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="77"/>
        <source>&amp;Language</source>
        <translation>&amp;Langue</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="79"/>
        <source>System default</source>
        <translation>Langue du système</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="89"/>
        <source>Language</source>
        <translation>Langue</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="89"/>
        <source>The new language takes effect the next time GazeLab starts.</source>
        <translation>La nouvelle langue prendra effet au prochain démarrage de GazeLab.</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="91"/>
        <source>&amp;Help</source>
        <translation>&amp;Aide</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="92"/>
        <source>&amp;About GazeLab</source>
        <translation>À &amp;propos de GazeLab</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="93"/>
        <source>About GazeLab</source>
        <translation>À propos de GazeLab</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="94"/>
        <source>GazeLab: a workstation for gaze experiments in human-robot interaction.
Running on the simulated lab.</source>
        <translation>GazeLab : un poste de travail pour les expériences de regard en interaction humain-robot.
Fonctionne sur le laboratoire simulé.</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="99"/>
        <source>Simulated lab, seed %1</source>
        <translation>Laboratoire simulé, graine %1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="132"/>
        <location filename="../ui/main_window.cc" line="138"/>
        <source>Robot–camera</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="132"/>
        <source>Calibrate the Kinect&apos;s colour camera first (Calibrate ▸ 1 or 2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="138"/>
        <source>The colour camera&apos;s calibration cannot be read:
%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="141"/>
        <source>Colour camera: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="181"/>
        <source>yes</source>
        <translation>oui</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="181"/>
        <source>no</source>
        <translation>non</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="182"/>
        <source>none</source>
        <translation>aucun</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="190"/>
        <source>lab time %1 s · frame %2 · looking at: %3</source>
        <translation>temps du labo %1 s · image %2 · regarde : %3</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="193"/>
        <source>(in flight)</source>
        <translation>(en mouvement)</translation>
    </message>
</context>
<context>
    <name>gazelab::RobotMarkerDriver</name>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="150"/>
        <source>Pose set done: %1 captured, %2 without the marker in view.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="152"/>
        <source>Pose %1 of %2: %3. %4 captured, %5 without the marker in view.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>gazelab::ZoomDriver</name>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="254"/>
        <source>All lens settings done (%1 skipped).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="255"/>
        <source>Lens setting %1 of %2 (zoom %3): %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="256"/>
        <source>pointing the head</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/calibration/wizard_specs.cc" line="256"/>
        <source>%1 of %2 views</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
