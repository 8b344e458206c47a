<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fr" sourcelanguage="en">
<context>
    <name>gazelab</name>
    <message>
        <location filename="../app/gazelab_main.cc" line="33" />
        <source>The lab file was refused:
%1</source>
        <translation>Le fichier de laboratoire a été refusé :
%1</translation>
    </message>
</context>
<context>
    <name>gazelab::MainWindow</name>
    <message>
        <location filename="../ui/main_window.cc" line="26" />
        <source>GazeLab — %1</source>
        <translation>GazeLab — %1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="33" />
        <source>Kinect colour: waiting for frames</source>
        <translation>Kinect couleur : en attente d'images</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="34" />
        <source>Kinect depth: waiting for frames</source>
        <translation>Kinect profondeur : en attente d'images</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="35" />
        <source>Active head, left camera</source>
        <translation>Tête active, caméra gauche</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="36" />
        <source>Active head, right camera</source>
        <translation>Tête active, caméra droite</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="37" />
        <source>Baxter's head camera</source>
        <translation>Caméra de tête de Baxter</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="38" />
        <source>&amp;File</source>
        <translation>&amp;Fichier</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="39" />
        <source>&amp;Quit</source>
        <translation>&amp;Quitter</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="41" />
        <source>&amp;View</source>
        <translation>&amp;Affichage</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="43" />
        <source>Kinect colour</source>
        <translation>Kinect couleur</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="44" />
        <source>Kinect depth</source>
        <translation>Kinect profondeur</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="45" />
        <source>Active head left</source>
        <translation>Tête active, gauche</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="46" />
        <source>Active head right</source>
        <translation>Tête active, droite</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="47" />
        <source>Baxter head camera</source>
        <translation>Caméra de tête de Baxter</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="50" />
        <source>Device</source>
        <translation>Appareil</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="50" />
        <source>Connected</source>
        <translation>Connecté</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="50" />
        <source>Fault</source>
        <translation>Défaut</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="50" />
        <source>Rate (Hz)</source>
        <translation>Fréquence (Hz)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="54" />
        <source>Devices</source>
        <translation>Appareils</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="60" />
        <source>&amp;Settings</source>
        <translation>&amp;Réglages</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="61" />
        <source>&amp;Language</source>
        <translation>&amp;Langue</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="63" />
        <source>System default</source>
        <translation>Langue du système</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="73" />
        <source>Language</source>
        <translation>Langue</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="73" />
        <source>The new language takes effect the next time GazeLab starts.</source>
        <translation>La nouvelle langue prendra effet au prochain démarrage de GazeLab.</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="75" />
        <source>&amp;Help</source>
        <translation>&amp;Aide</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="76" />
        <source>&amp;About GazeLab</source>
        <translation>À &amp;propos de GazeLab</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="77" />
        <source>About GazeLab</source>
        <translation>À propos de GazeLab</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="78" />
        <source>GazeLab: a workstation for gaze experiments in human-robot interaction.
Running on the simulated lab.</source>
        <translation>GazeLab : un poste de travail pour les expériences de regard en interaction humain-robot.
Fonctionne sur le laboratoire simulé.</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="83" />
        <source>Simulated lab, seed %1</source>
        <translation>Laboratoire simulé, graine %1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="128" />
        <source>yes</source>
        <translation>oui</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="128" />
        <source>no</source>
        <translation>non</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="129" />
        <source>none</source>
        <translation>aucun</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="137" />
        <source>lab time %1 s · frame %2 · looking at: %3</source>
        <translation>temps du labo %1 s · image %2 · regarde : %3</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cc" line="140" />
        <source>(in flight)</source>
        <translation>(en mouvement)</translation>
    </message>
</context>
</TS>