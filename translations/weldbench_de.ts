<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>main</name>
    <message>
        <source>WeldBench: calibration and inspection workbench for robotic welding cells.</source>
        <translation>WeldBench: Kalibrier- und Prüfwerkbank für robotergestützte Schweißzellen.</translation>
    </message>
    <message>
        <source>Load the scan, save a PNG of the window to FILE and exit.</source>
        <translation>Scan laden, ein PNG des Fensters als FILE speichern und beenden.</translation>
    </message>
    <message>
        <source>Window size for --screenshot (default 1280x800).</source>
        <translation>Fenstergröße für --screenshot (Standard 1280x800).</translation>
    </message>
    <message>
        <source>User-interface language: en, de or zh_CN.</source>
        <translation>Sprache der Oberfläche: en, de oder zh_CN.</translation>
    </message>
    <message>
        <source>A point cloud file to open.</source>
        <translation>Zu öffnende Punktwolkendatei.</translation>
    </message>
</context>
<context>
    <name>wb::CloudView</name>
    <message>
        <source>Eye-dome lighting does not work with this OpenGL driver.</source>
        <translation>Eye-Dome-Lighting funktioniert mit diesem OpenGL-Treiber nicht.</translation>
    </message>
    <message>
        <source>Point (%1, %2, %3) mm</source>
        <translation>Punkt (%1; %2; %3) mm</translation>
    </message>
    <message>
        <source>Distance %1 mm (dx %2, dy %3, dz %4 mm)</source>
        <translation>Abstand %1 mm (dx %2, dy %3, dz %4 mm)</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>Scale &amp;bar</source>
        <translation>&amp;Maßstab</translation>
    </message>
    <message>
        <source>Look along the model &amp;normal</source>
        <translation>Entlang der Modell&amp;normalen blicken</translation>
    </message>
    <message>
        <source>&amp;Eye-dome lighting</source>
        <translation>&amp;Eye-Dome-Lighting</translation>
    </message>
    <message>
        <source>Looks along the normal of the fitted plane of the current preview.</source>
        <translation>Blickt entlang der Normalen der eingepassten Ebene der aktuellen Vorschau.</translation>
    </message>
</context>
<context>
    <name>wb::ClusterTable</name>
    <message>
        <source>Click a row to highlight that cluster in the view; click it again to show all.</source>
        <translation>Klicken Sie auf eine Zeile, um diesen Cluster in der Ansicht hervorzuheben; erneut klicken zeigt alle.</translation>
    </message>
    <message>
        <source>Id</source>
        <translation>Nr.</translation>
    </message>
    <message>
        <source>Points</source>
        <translation>Punkte</translation>
    </message>
    <message>
        <source>Centroid (mm)</source>
        <translation>Schwerpunkt (mm)</translation>
    </message>
    <message>
        <source>Extent (mm)</source>
        <translation>Ausdehnung (mm)</translation>
    </message>
    <message>
        <source>Centroid (mm): %1</source>
        <translation>Schwerpunkt (mm): %1</translation>
    </message>
    <message>
        <source>Extent along x, y, z (mm): %1</source>
        <translation>Ausdehnung entlang x, y, z (mm): %1</translation>
    </message>
</context>
<context>
    <name>wb::ColourBar</name>
    <message>
        <source>%1 … %2 %3</source>
        <translation>%1 … %2 %3</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
</context>
<context>
    <name>wb::ControlChart</name>
    <message>
        <source>UCL</source>
        <translation>OEG</translation>
    </message>
    <message>
        <source>LCL</source>
        <translation>UEG</translation>
    </message>
    <message>
        <source>CL</source>
        <translation>ML</translation>
    </message>
    <message>
        <source>USL</source>
        <translation>OSG</translation>
    </message>
    <message>
        <source>LSL</source>
        <translation>USG</translation>
    </message>
    <message>
        <source>USL %1 ↑</source>
        <translation>OSG %1 ↑</translation>
    </message>
    <message>
        <source>LSL %1 ↓</source>
        <translation>USG %1 ↓</translation>
    </message>
    <message>
        <source>Point %1: %2</source>
        <translation>Punkt %1: %2</translation>
    </message>
</context>
<context>
    <name>wb::ExportDialog</name>
    <message>
        <source>Export robot program</source>
        <translation>Roboterprogramm exportieren</translation>
    </message>
    <message>
        <source>Plan:</source>
        <translation>Plan:</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Durchsuchen…</translation>
    </message>
    <message>
        <source>Controller:</source>
        <translation>Steuerung:</translation>
    </message>
    <message>
        <source>Warnings:</source>
        <translation>Warnungen:</translation>
    </message>
    <message>
        <source>Save program…</source>
        <translation>Programm speichern…</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Schließen</translation>
    </message>
    <message>
        <source>a plan JSON file (from mesh --plan, a seam planner or by hand)</source>
        <translation>eine Plan-JSON-Datei (von mesh --plan, einem Nahtplaner oder von Hand)</translation>
    </message>
    <message>
        <source>Choose a plan to see its program.</source>
        <translation>Wählen Sie einen Plan, um sein Programm zu sehen.</translation>
    </message>
    <message>
        <source>Refused: %1</source>
        <translation>Abgelehnt: %1</translation>
    </message>
    <message>
        <source>%1: %2 moves in %3 file(s), %4 warning(s).</source>
        <translation>%1: %2 Bewegungen in %3 Datei(en), %4 Warnung(en).</translation>
    </message>
    <message>
        <source>Open plan</source>
        <translation>Plan öffnen</translation>
    </message>
    <message>
        <source>Plans (*.json);;All files (*)</source>
        <translation>Pläne (*.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>%1: the file name must be the program name %2 for this controller</source>
        <translation>%1: Für diese Steuerung muss der Dateiname der Programmname %2 sein</translation>
    </message>
    <message>
        <source>Saved %1.</source>
        <translation>%1 gespeichert.</translation>
    </message>
    <message>
        <source>Save program</source>
        <translation>Programm speichern</translation>
    </message>
    <message>
        <source>Program (*%1)</source>
        <translation>Programm (*%1)</translation>
    </message>
    <message>
        <source>Plan in the camera frame</source>
        <translation>Plan im Kamerakoordinatensystem</translation>
    </message>
    <message>
        <source>The plan is in the camera frame, not in the robot base or a user frame: the program would send the robot to the wrong place.

Plan with a hand-eye result and the shooting pose, or a UCS result (Robot frame on the planning page).

Save it anyway, with the warning in its header?</source>
        <translation>Der Plan liegt im Kamerakoordinatensystem, nicht in der Roboterbasis oder einem Benutzerkoordinatensystem: Das Programm würde den Roboter an die falsche Stelle schicken.

Planen Sie mit einem Hand-Auge-Ergebnis und der Aufnahmepose oder mit einem UCS-Ergebnis (Roboterkoordinatensystem auf der Planungsseite).

Trotzdem speichern, mit der Warnung im Programmkopf?</translation>
    </message>
    <message>
        <source>Not saved: the plan is in the camera frame.</source>
        <translation>Nicht gespeichert: Der Plan liegt im Kamerakoordinatensystem.</translation>
    </message>
</context>
<context>
    <name>wb::FrameDock</name>
    <message>
        <source>Frame</source>
        <translation>Frame</translation>
    </message>
    <message>
        <source>Open &amp;frame…</source>
        <translation>&amp;Frame öffnen…</translation>
    </message>
    <message>
        <source>A camera frame (image, organised cloud or depth image, intrinsics) or a stereo pair, shown beside the 3-D view; the frame&apos;s cloud becomes the scan</source>
        <translation>Ein Kamera-Frame (Bild, organisierte Punktwolke oder Tiefenbild, Intrinsik) oder ein Stereopaar, neben der 3-D-Ansicht gezeigt; die Punktwolke des Frames wird zum Scan</translation>
    </message>
</context>
<context>
    <name>wb::FrameFileRows</name>
    <message>
        <source>Images (*.png *.tif *.tiff *.jpg *.jpeg *.bmp);;All files (*)</source>
        <translation>Bilder (*.png *.tif *.tiff *.jpg *.jpeg *.bmp);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Left image:</source>
        <translation>Linkes Bild:</translation>
    </message>
    <message>
        <source>the left camera&apos;s image</source>
        <translation>das Bild der linken Kamera</translation>
    </message>
    <message>
        <source>Open the left image</source>
        <translation>Linkes Bild öffnen</translation>
    </message>
    <message>
        <source>Right image:</source>
        <translation>Rechtes Bild:</translation>
    </message>
    <message>
        <source>Open the right image</source>
        <translation>Rechtes Bild öffnen</translation>
    </message>
    <message>
        <source>Calibration:</source>
        <translation>Kalibrierung:</translation>
    </message>
    <message>
        <source>Open the stereo calibration</source>
        <translation>Stereokalibrierung öffnen</translation>
    </message>
    <message>
        <source>Stereo calibrations (*.yaml *.yml *.xml *.json);;All files (*)</source>
        <translation>Stereokalibrierungen (*.yaml *.yml *.xml *.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Image:</source>
        <translation>Bild:</translation>
    </message>
    <message>
        <source>grey or colour image, 8- or 16-bit</source>
        <translation>Grau- oder Farbbild, 8 oder 16 Bit</translation>
    </message>
    <message>
        <source>Open an image</source>
        <translation>Bild öffnen</translation>
    </message>
    <message>
        <source>Cloud or depth:</source>
        <translation>Wolke oder Tiefe:</translation>
    </message>
    <message>
        <source>Open the frame&apos;s cloud or depth image</source>
        <translation>Punktwolke oder Tiefenbild des Frames öffnen</translation>
    </message>
    <message>
        <source>Organised clouds and depth images (*.pcd *.png *.tif *.tiff);;All files (*)</source>
        <translation>Organisierte Punktwolken und Tiefenbilder (*.pcd *.png *.tif *.tiff);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Intrinsics:</source>
        <translation>Intrinsik:</translation>
    </message>
    <message>
        <source>Open the camera intrinsics</source>
        <translation>Kamera-Intrinsik öffnen</translation>
    </message>
    <message>
        <source>Intrinsics (*.yaml *.yml *.xml *.json);;All files (*)</source>
        <translation>Intrinsik (*.yaml *.yml *.xml *.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Durchsuchen…</translation>
    </message>
</context>
<context>
    <name>wb::FrameView</name>
    <message>
        <source>Rectifying…</source>
        <translation>Rektifiziere…</translation>
    </message>
    <message>
        <source>Rectified</source>
        <translation>Rektifiziert</translation>
    </message>
    <message>
        <source>Both images remapped through the pair&apos;s calibration (cv::stereoRectify), with horizontal lines every %1 px: a point lies on the same line in both images when the rectification is right</source>
        <translation>Beide Bilder über die Kalibrierung des Paars umgerechnet (cv::stereoRectify), mit waagerechten Linien alle %1 px: Ist die Rektifizierung richtig, liegt ein Punkt in beiden Bildern auf derselben Linie</translation>
    </message>
    <message>
        <source>Open a frame (File &gt; Open frame…) or drop a folder holding one.</source>
        <translation>Öffnen Sie einen Frame (Datei &gt; Frame öffnen…) oder ziehen Sie einen Ordner mit einem Frame hierher.</translation>
    </message>
    <message>
        <source>Left image: u %1, v %2</source>
        <translation>Linkes Bild: u %1, v %2</translation>
    </message>
    <message>
        <source>Right image: u %1, v %2</source>
        <translation>Rechtes Bild: u %1, v %2</translation>
    </message>
    <message>
        <source>Rectified pair: a point lies on the same green line in both images.</source>
        <translation>Rektifiziertes Paar: Ein Punkt liegt in beiden Bildern auf derselben grünen Linie.</translation>
    </message>
    <message>
        <source>Stereo pair as read; tick Rectified to check the calibration.</source>
        <translation>Stereopaar wie gelesen; „Rektifiziert“ ankreuzen, um die Kalibrierung zu prüfen.</translation>
    </message>
    <message>
        <source>3-D point (%1, %2, %3) mm at pixel u %4, v %5</source>
        <translation>3-D-Punkt (%1, %2, %3) mm bei Pixel u %4, v %5</translation>
    </message>
    <message>
        <source>Hover over a pixel for its 3-D point; click to mark it in the 3-D view.</source>
        <translation>Zeigen Sie auf ein Pixel für seinen 3-D-Punkt; ein Klick markiert ihn in der 3-D-Ansicht.</translation>
    </message>
    <message>
        <source>u %1, v %2: no depth</source>
        <translation>u %1, v %2: keine Tiefe</translation>
    </message>
    <message>
        <source>u %1, v %2: x %3, y %4, z %5 mm</source>
        <translation>u %1, v %2: x %3, y %4, z %5 mm</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
</context>
<context>
    <name>wb::GrooveSectionView</name>
    <message>
        <source>x across (mm)   ·   z up from the top surface (mm)   ·   equal scale</source>
        <translation>x quer (mm)   ·   z über der Oberfläche (mm)   ·   gleicher Maßstab</translation>
    </message>
    <message>
        <source>mm²</source>
        <translation>mm²</translation>
    </message>
    <message>
        <source>%1 mm²</source>
        <translation>%1 mm²</translation>
    </message>
    <message>
        <source>● profile points   — plate tops   — bevels   ○ Pt1-Pt4</source>
        <translation>● Profilpunkte   — Blechoberseiten   — Fugenflanken   ○ Pt1-Pt4</translation>
    </message>
    <message>
        <source>Rejected (%1): the feature points are filled from its neighbours</source>
        <translation>Verworfen (%1): die Merkmalspunkte stammen von den Nachbarschnitten</translation>
    </message>
    <message>
        <source>No bead layout: %1</source>
        <translation>Keine Raupenaufteilung: %1</translation>
    </message>
    <message>
        <source>layer %1</source>
        <translation>Lage %1</translation>
    </message>
</context>
<context>
    <name>wb::HandEyePage</name>
    <message>
        <source>Inputs</source>
        <translation>Eingaben</translation>
    </message>
    <message>
        <source>Eye-in-hand (camera on the flange)</source>
        <translation>Eye-in-Hand (Kamera am Flansch)</translation>
    </message>
    <message>
        <source>Eye-to-hand (camera fixed, target on the flange)</source>
        <translation>Eye-to-Hand (Kamera fest, Target am Flansch)</translation>
    </message>
    <message>
        <source>Setup</source>
        <translation>Aufbau</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Durchsuchen…</translation>
    </message>
    <message>
        <source>Robot poses (base_T_gripper)</source>
        <translation>Roboterposen (base_T_gripper)</translation>
    </message>
    <message>
        <source>Target poses (camera_T_target CSV)</source>
        <translation>Target-Posen (camera_T_target-CSV)</translation>
    </message>
    <message>
        <source>Images (list file)</source>
        <translation>Bilder (Listendatei)</translation>
    </message>
    <message>
        <source>3-D features (CSV)</source>
        <translation>3D-Merkmale (CSV)</translation>
    </message>
    <message>
        <source>Observations</source>
        <translation>Beobachtungen</translation>
    </message>
    <message>
        <source>Observation file</source>
        <translation>Beobachtungsdatei</translation>
    </message>
    <message>
        <source>KIND:ROWSxCOLS:PITCH_MM with KIND circles, acircles, modified, chessboard or charuco</source>
        <translation>KIND:ROWSxCOLS:PITCH_MM mit KIND circles, acircles, modified, chessboard oder charuco</translation>
    </message>
    <message>
        <source>Grid (images)</source>
        <translation>Raster (Bilder)</translation>
    </message>
    <message>
        <source>fx,fy,cx,cy[,k1,k2,p1,p2,k3] or a YAML file; empty: calibrate</source>
        <translation>fx,fy,cx,cy[,k1,k2,p1,p2,k3] oder eine YAML-Datei; leer: kalibrieren</translation>
    </message>
    <message>
        <source>Intrinsics (images)</source>
        <translation>Intrinsische Parameter (Bilder)</translation>
    </message>
    <message>
        <source>quat/abb: qw,qx,qy,qz; kuka: Rz(A) Ry(B) Rx(C); rpy (fanuc, yaskawa): Rz(R) Ry(P) Rx(W); ur: metres and rotation vector; matrix: m00..m33</source>
        <translation>quat/abb: qw,qx,qy,qz; kuka: Rz(A) Ry(B) Rx(C); rpy (fanuc, yaskawa): Rz(R) Ry(P) Rx(W); ur: Meter und Rotationsvektor; matrix: m00..m33</translation>
    </message>
    <message>
        <source>Robot convention</source>
        <translation>Roboterkonvention</translation>
    </message>
    <message>
        <source>First pose</source>
        <translation>Erste Pose</translation>
    </message>
    <message>
        <source>Calibrate</source>
        <translation>Kalibrieren</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Save JSON…</source>
        <translation>JSON speichern…</translation>
    </message>
    <message>
        <source>Export frames…</source>
        <translation>Koordinatensysteme exportieren…</translation>
    </message>
    <message>
        <source>Pose</source>
        <translation>Pose</translation>
    </message>
    <message>
        <source>Rotation (deg)</source>
        <translation>Rotation (deg)</translation>
    </message>
    <message>
        <source>Translation (mm)</source>
        <translation>Translation (mm)</translation>
    </message>
    <message>
        <source>Normalised</source>
        <translation>Normiert</translation>
    </message>
    <message>
        <source>Outlier</source>
        <translation>Ausreißer</translation>
    </message>
    <message>
        <source>Save the hand-eye result</source>
        <translation>Ergebnis der Hand-Auge-Kalibrierung speichern</translation>
    </message>
    <message>
        <source>JSON (*.json)</source>
        <translation>JSON (*.json)</translation>
    </message>
    <message>
        <source>Export prefix (writes .yaml and vendor files)</source>
        <translation>Export-Präfix (schreibt .yaml- und Herstellerdateien)</translation>
    </message>
    <message>
        <source>Robot poses</source>
        <translation>Roboterposen</translation>
    </message>
    <message>
        <source>CSV (*.csv *.txt)</source>
        <translation>CSV (*.csv *.txt)</translation>
    </message>
    <message>
        <source>(no robot file)</source>
        <translation>(keine Roboterdatei)</translation>
    </message>
    <message>
        <source>%1 poses read as %2. Pose 1 (line %3): position (%4, %5, %6) mm; flange z axis in the base (%7, %8, %9); quaternion (%10, %11, %12, %13); W, P, R (%14, %15, %16) deg.</source>
        <translation>%1 Posen gelesen als %2. Pose 1 (Zeile %3): Position (%4, %5, %6) mm; Flansch-z-Achse in der Basis (%7, %8, %9); Quaternion (%10, %11, %12, %13); W, P, R (%14, %15, %16) deg.</translation>
    </message>
    <message>
        <source>Calibrating…</source>
        <translation>Kalibrierung läuft…</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>Abgebrochen.</translation>
    </message>
    <message>
        <source>Not calibrated: %1</source>
        <translation>Nicht kalibriert: %1</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt; = translation (%2, %3, %4) mm, rotation %5 deg. Method %6. Residual RMS %7 deg, %8 mm over %9 poses, %10 outliers.&lt;br&gt;One sigma: translation (%11, %12, %13) mm, rotation (%14, %15, %16) deg.</source>
        <translation>&lt;b&gt;%1&lt;/b&gt; = Translation (%2, %3, %4) mm, Rotation %5 deg. Methode %6. Residuen-RMS %7 deg, %8 mm über %9 Posen, %10 Ausreißer.&lt;br&gt;Eine Standardabweichung: Translation (%11, %12, %13) mm, Rotation (%14, %15, %16) deg.</translation>
    </message>
    <message>
        <source>&lt;br&gt;Reprojection RMS %1 px.</source>
        <translation>&lt;br&gt;Rückprojektions-RMS %1 px.</translation>
    </message>
    <message>
        <source>&lt;br&gt;3-D point RMS %1 mm.</source>
        <translation>&lt;br&gt;3D-Punkt-RMS %1 mm.</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>ja</translation>
    </message>
    <message>
        <source>no</source>
        <translation>nein</translation>
    </message>
    <message>
        <source>base (large), flange poses and camera at each pose (small), target</source>
        <translation>Basis (groß), Flanschposen und Kamera in jeder Pose (klein), Target</translation>
    </message>
    <message>
        <source>base (large), flange poses and target at each pose (small), camera</source>
        <translation>Basis (groß), Flanschposen und Target in jeder Pose (klein), Kamera</translation>
    </message>
    <message>
        <source>KUKA (X, Y, Z, A, B, C)</source>
        <translation>KUKA (X, Y, Z, A, B, C)</translation>
    </message>
    <message>
        <source>Fanuc, Yaskawa (X, Y, Z, W, P, R)</source>
        <translation>Fanuc, Yaskawa (X, Y, Z, W, P, R)</translation>
    </message>
    <message>
        <source>ABB (X, Y, Z, q1, q2, q3, q4)</source>
        <translation>ABB (X, Y, Z, q1, q2, q3, q4)</translation>
    </message>
    <message>
        <source>UR (X, Y, Z, RX, RY, RZ as in p[…])</source>
        <translation>UR (X, Y, Z, RX, RY, RZ wie in p[…])</translation>
    </message>
    <message>
        <source>Skip images without the target</source>
        <translation>Bilder ohne Target überspringen</translation>
    </message>
    <message>
        <source>Leave out the images in which the target is not found instead of stopping</source>
        <translation>Bilder, in denen das Target nicht gefunden wird, auslassen statt abzubrechen</translation>
    </message>
    <message>
        <source>For the robot</source>
        <translation>Für den Roboter</translation>
    </message>
    <message>
        <source>KUKA: R = Rz(A) Ry(B) Rx(C); Fanuc, Yaskawa: R = Rz(R) Ry(P) Rx(W); ABB: quaternion, q1 the scalar part; UR: metres and rotation vector in radians. Select cells and press Ctrl+C to copy them.</source>
        <translation>KUKA: R = Rz(A) Ry(B) Rx(C); Fanuc, Yaskawa: R = Rz(R) Ry(P) Rx(W); ABB: Quaternion, q1 der Skalarteil; UR: Meter und Rotationsvektor in Radiant. Zellen auswählen und Strg+C drücken, um sie zu kopieren.</translation>
    </message>
    <message>
        <source>The inputs changed: press Calibrate for a new result.</source>
        <translation>Die Eingaben haben sich geändert: für ein neues Ergebnis auf Kalibrieren drücken.</translation>
    </message>
    <message>
        <source>the inputs changed during the run; press Calibrate again.</source>
        <translation>die Eingaben haben sich während des Laufs geändert; erneut auf Kalibrieren drücken.</translation>
    </message>
    <message>
        <source>m</source>
        <translation>m</translation>
    </message>
    <message>
        <source>mm</source>
        <translation>mm</translation>
    </message>
    <message>
        <source>rad</source>
        <translation>rad</translation>
    </message>
    <message>
        <source>deg</source>
        <translation>deg</translation>
    </message>
    <message>
        <source>Transform</source>
        <translation>Transformation</translation>
    </message>
    <message>
        <source>Tool %1</source>
        <translation>Werkzeug %1</translation>
    </message>
    <message>
        <source>Frame %1</source>
        <translation>Koordinatensystem %1</translation>
    </message>
</context>
<context>
    <name>wb::HistogramWidget</name>
    <message>
        <source>no data</source>
        <translation>keine Daten</translation>
    </message>
    <message numerus="yes">
        <source>%1 point(s) beyond ±%2 mm</source>
        <translation>
            <numerusform>%1 Punkt jenseits von ±%2 mm</numerusform>
            <numerusform>%1 Punkte jenseits von ±%2 mm</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>wb::InspectionPage</name>
    <message>
        <source>The cross-section of the current slice appears here.</source>
        <translation>Hier erscheint der Querschnitt des aktuellen Schnitts.</translation>
    </message>
    <message>
        <source>h, b and the throat along the weld appear here.</source>
        <translation>Hier erscheinen h, b und die Nahtdicke entlang der Naht.</translation>
    </message>
    <message>
        <source>Inspecting: %1…</source>
        <translation>Prüfung: %1…</translation>
    </message>
    <message>
        <source>Inspection</source>
        <translation>Prüfung</translation>
    </message>
    <message>
        <source>Open scan…</source>
        <translation>Scan öffnen…</translation>
    </message>
    <message>
        <source>(no scan)</source>
        <translation>(kein Scan)</translation>
    </message>
    <message>
        <source>Seed 002 pipeline (for comparison)</source>
        <translation type="vanished">Seed-002-Pipeline (zum Vergleich)</translation>
    </message>
    <message>
        <source>Default (no hand-set ranges)</source>
        <translation type="vanished">Standard (keine von Hand gesetzten Bereiche)</translation>
    </message>
    <message>
        <source>not given</source>
        <translation>nicht angegeben</translation>
    </message>
    <message>
        <source>Standard</source>
        <translation>Norm</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>Starten</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Export HTML…</source>
        <translation>HTML exportieren…</translation>
    </message>
    <message>
        <source>Export PDF…</source>
        <translation>PDF exportieren…</translation>
    </message>
    <message>
        <source>This slice</source>
        <translation>Dieser Schnitt</translation>
    </message>
    <message>
        <source>Position s</source>
        <translation>Position s</translation>
    </message>
    <message>
        <source>Leg height h</source>
        <translation>Schenkelhöhe h</translation>
    </message>
    <message>
        <source>Leg width b</source>
        <translation>Schenkelbreite b</translation>
    </message>
    <message>
        <source>Throat a</source>
        <translation>Nahtdicke a</translation>
    </message>
    <message>
        <source>Convexity</source>
        <translation>Überwölbung</translation>
    </message>
    <message>
        <source>Face width</source>
        <translation>Nahtbreite</translation>
    </message>
    <message>
        <source>Toe angles (base / rib)</source>
        <translation>Nahtübergangswinkel
(Grundblech / Steg)</translation>
    </message>
    <message>
        <source>Area</source>
        <translation>Fläche</translation>
    </message>
    <message>
        <source>Asymmetry |h − b|</source>
        <translation>Asymmetrie |h − b|</translation>
    </message>
    <message>
        <source>Points</source>
        <translation>Punkte</translation>
    </message>
    <message>
        <source>Verdict of this slice</source>
        <translation>Bewertung dieses Schnitts</translation>
    </message>
    <message>
        <source>Slice</source>
        <translation>Schnitt</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>Bewertung</translation>
    </message>
    <message>
        <source>Export the HTML report</source>
        <translation>HTML-Bericht exportieren</translation>
    </message>
    <message>
        <source>HTML report (*.html)</source>
        <translation>HTML-Bericht (*.html)</translation>
    </message>
    <message>
        <source>Report written to %1.</source>
        <translation>Bericht nach %1 geschrieben.</translation>
    </message>
    <message>
        <source>Export the PDF report</source>
        <translation>PDF-Bericht exportieren</translation>
    </message>
    <message>
        <source>PDF report (*.pdf)</source>
        <translation>PDF-Bericht (*.pdf)</translation>
    </message>
    <message>
        <source>Open a scan of a T-joint and press Run.</source>
        <translation>Öffnen Sie einen Scan eines T-Stoßes und klicken Sie auf Starten.</translation>
    </message>
    <message>
        <source>%1 — %2 points</source>
        <translation>%1 — %2 Punkte</translation>
    </message>
    <message>
        <source>%1: the scan is under 5 units across, probably in metres; the inspection expects millimetres.</source>
        <translation>%1: Der Scan ist kleiner als 5 Einheiten, also wohl in Metern; die Prüfung erwartet Millimeter.</translation>
    </message>
    <message>
        <source>Press Run to inspect %1.</source>
        <translation>Klicken Sie auf Starten, um %1 zu prüfen.</translation>
    </message>
    <message>
        <source>Open a T-joint scan</source>
        <translation>Scan eines T-Stoßes öffnen</translation>
    </message>
    <message>
        <source>Point clouds (%1)</source>
        <translation>Punktwolken (%1)</translation>
    </message>
    <message>
        <source>Reading %1…</source>
        <translation>%1 wird gelesen…</translation>
    </message>
    <message>
        <source>No scan: open a scan of a T-joint first.</source>
        <translation>Kein Scan: Öffnen Sie zuerst einen Scan eines T-Stoßes.</translation>
    </message>
    <message>
        <source>Inspecting %1…</source>
        <translation>%1 wird geprüft…</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>Abgebrochen.</translation>
    </message>
    <message>
        <source>Cancelled; the last result stays.</source>
        <translation>Abgebrochen; das letzte Ergebnis bleibt.</translation>
    </message>
    <message>
        <source>Not measured: %1</source>
        <translation>Nicht gemessen: %1</translation>
    </message>
    <message>
        <source>%1: %2 of %3 slices measured along %4 mm of weld in %5 ms.</source>
        <translation type="vanished">%1: %2 von %3 Schnitten gemessen entlang %4 mm Naht in %5 ms.</translation>
    </message>
    <message>
        <source>not graded</source>
        <translation>nicht bewertet</translation>
    </message>
    <message>
        <source>%1° ± %2°</source>
        <translation>%1° ± %2°</translation>
    </message>
    <message>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>Welding angle %1 (from the two plate planes). Mean h %2 mm, b %3 mm, throat %4 mm.</source>
        <translation>Schweißwinkel %1 (aus den beiden Blechebenen). Mittelwerte: h %2 mm, b %3 mm, Nahtdicke %4 mm.</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Level %1 required: %2</source>
        <translation>Bewertungsgruppe %1 gefordert: %2</translation>
    </message>
    <message>
        <source>%1, every level&apos;s verdict and its reasons below.</source>
        <translation>%1; die Bewertung jeder Gruppe und ihre Gründe stehen unten.</translation>
    </message>
    <message>
        <source>s = %1 of %2 mm (slice %3 of %4)</source>
        <translation>s = %1 von %2 mm (Schnitt %3 von %4)</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>%1° / %2°</source>
        <translation>%1° / %2°</translation>
    </message>
    <message>
        <source>%1 mm²</source>
        <translation>%1 mm²</translation>
    </message>
    <message>
        <source>not measured</source>
        <translation>nicht gemessen</translation>
    </message>
    <message>
        <source>The seed 002 pipeline finds only the toes, not the weld face.</source>
        <translation>Die Seed-002-Pipeline findet nur die Nahtübergänge, nicht die Nahtoberfläche.</translation>
    </message>
    <message>
        <source>not measured: %1</source>
        <translation>nicht gemessen: %1</translation>
    </message>
    <message>
        <source>root line</source>
        <translation>Wurzellinie</translation>
    </message>
    <message>
        <source>%1: %2 of %3 slices measured along %4 mm of weld in %5 ms (the inspection itself %6 ms).</source>
        <translation>%1: %2 von %3 Schnitten gemessen entlang %4 mm Naht in %5 ms (davon die Prüfung selbst %6 ms).</translation>
    </message>
    <message>
        <source>Save as job…</source>
        <translation>Als Auftrag speichern…</translation>
    </message>
    <message>
        <source>These settings as a production job: weldbench-cli run-job or watch inspects every scan of a station with them and records the results</source>
        <translation>Diese Einstellungen als Produktionsauftrag: weldbench-cli run-job oder watch prüft damit jeden Scan einer Station und zeichnet die Ergebnisse auf</translation>
    </message>
    <message>
        <source>Save as job</source>
        <translation>Als Auftrag speichern</translation>
    </message>
    <message>
        <source>e.g. bracket-T6</source>
        <translation>z. B. bracket-T6</translation>
    </message>
    <message>
        <source>An SQLite file (relative to the job) or a postgresql:// connection string</source>
        <translation>Eine SQLite-Datei (relativ zum Auftrag) oder eine postgresql://-Verbindung</translation>
    </message>
    <message>
        <source>Part type:</source>
        <translation>Teiletyp:</translation>
    </message>
    <message>
        <source>Station:</source>
        <translation>Station:</translation>
    </message>
    <message>
        <source>Database:</source>
        <translation>Datenbank:</translation>
    </message>
    <message>
        <source>Save the job</source>
        <translation>Auftrag speichern</translation>
    </message>
    <message>
        <source>Jobs (*.json)</source>
        <translation>Aufträge (*.json)</translation>
    </message>
    <message>
        <source>Job written to %1: weldbench-cli run-job %2 SCAN… or watch %2 --folder IN/</source>
        <translation>Auftrag in %1 geschrieben: weldbench-cli run-job %2 SCAN… oder watch %2 --folder IN/</translation>
    </message>
</context>
<context>
    <name>wb::LayerTree</name>
    <message>
        <source>Rename layer %1 to %2</source>
        <translation>Layer %1 in %2 umbenennen</translation>
    </message>
    <message>
        <source>Run recipe %1</source>
        <translation>Rezept %1 ausführen</translation>
    </message>
    <message>
        <source>The scan as loaded</source>
        <translation>Der Scan wie geladen</translation>
    </message>
    <message>
        <source>Recipe: %1</source>
        <translation>Rezept: %1</translation>
    </message>
    <message>
        <source>Layer</source>
        <translation>Layer</translation>
    </message>
    <message>
        <source>Points</source>
        <translation>Punkte</translation>
    </message>
    <message>
        <source>Stage preview</source>
        <translation>Schrittvorschau</translation>
    </message>
    <message>
        <source>Height</source>
        <translation>Höhe</translation>
    </message>
    <message>
        <source>Single colour</source>
        <translation>Einheitliche Farbe</translation>
    </message>
    <message>
        <source>How the selected layer&apos;s points are coloured</source>
        <translation>Wie die Punkte des gewählten Layers eingefärbt werden</translation>
    </message>
    <message>
        <source>The single colour of the selected layer</source>
        <translation>Die einheitliche Farbe des gewählten Layers</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source>Point size of the selected layer</source>
        <translation>Punktgröße des gewählten Layers</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Löschen</translation>
    </message>
    <message>
        <source>Deletes the selected layer (Ctrl+Z brings it back); the scan stays.</source>
        <translation>Löscht den gewählten Layer (Strg+Z holt ihn zurück); der Scan bleibt.</translation>
    </message>
    <message>
        <source>Save layer as cloud…</source>
        <translation>Layer als Punktwolke speichern…</translation>
    </message>
    <message>
        <source>Writes the layer&apos;s points with the scan&apos;s fields as a PCD or PLY file</source>
        <translation>Schreibt die Punkte des Layers mit den Feldern des Scans als PCD- oder PLY-Datei</translation>
    </message>
    <message>
        <source>Delete layer</source>
        <translation>Layer löschen</translation>
    </message>
</context>
<context>
    <name>wb::MainWindow</name>
    <message>
        <source>Point clouds (%1);;All files (*)</source>
        <translation>Punktwolken (%1);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>Ö&amp;ffnen…</translation>
    </message>
    <message>
        <source>Open &amp;sample</source>
        <translation>&amp;Beispielscan öffnen</translation>
    </message>
    <message>
        <source>&amp;Recent files</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>B&amp;eenden</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>&amp;Fit</source>
        <translation>&amp;Einpassen</translation>
    </message>
    <message>
        <source>&amp;Top</source>
        <translation>&amp;Oben</translation>
    </message>
    <message>
        <source>F&amp;ront</source>
        <translation>&amp;Vorne</translation>
    </message>
    <message>
        <source>&amp;Side</source>
        <translation>&amp;Seite</translation>
    </message>
    <message>
        <source>&amp;Isometric</source>
        <translation>&amp;Isometrisch</translation>
    </message>
    <message>
        <source>&amp;Settings</source>
        <translation>&amp;Einstellungen</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Sprache</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>&amp;About WeldBench</source>
        <translation>Über &amp;WeldBench</translation>
    </message>
    <message>
        <source>Scan</source>
        <translation>Scan</translation>
    </message>
    <message>
        <source>File:</source>
        <translation>Datei:</translation>
    </message>
    <message>
        <source>Points:</source>
        <translation>Punkte:</translation>
    </message>
    <message>
        <source>Bounds (mm):</source>
        <translation>Bereich (mm):</translation>
    </message>
    <message>
        <source>Size (mm):</source>
        <translation>Größe (mm):</translation>
    </message>
    <message>
        <source>Dropped:</source>
        <translation>Verworfen:</translation>
    </message>
    <message>
        <source>Scale ×1000</source>
        <translation>×1000 skalieren</translation>
    </message>
    <message>
        <source>Keep as is</source>
        <translation>So lassen</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Stop loading</source>
        <translation>Laden abbrechen</translation>
    </message>
    <message>
        <source>Open a scan (File &gt; Open…) or drop a file here.</source>
        <translation>Scan öffnen (Datei &gt; Öffnen…) oder eine Datei hierher ziehen.</translation>
    </message>
    <message>
        <source>No scan loaded</source>
        <translation>Kein Scan geladen</translation>
    </message>
    <message>
        <source>%1 (scaled ×1000)</source>
        <translation>%1 (×1000 skaliert)</translation>
    </message>
    <message>
        <source>1 point</source>
        <translation>1 Punkt</translation>
    </message>
    <message>
        <source>%1 points</source>
        <translation>%1 Punkte</translation>
    </message>
    <message>
        <source>no NaN/Inf points</source>
        <translation>keine NaN/Inf-Punkte</translation>
    </message>
    <message>
        <source>%1 NaN/Inf points</source>
        <translation>%1 NaN/Inf-Punkte</translation>
    </message>
    <message>
        <source>The scan is only %1 units across: it is probably in metres. Scale it by 1000 to millimetres?</source>
        <translation>Der Scan ist nur %1 Einheiten groß, also wohl in Metern. Mit 1000 auf Millimeter skalieren?</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(keine)</translation>
    </message>
    <message>
        <source>&amp;Clear list</source>
        <translation>Liste &amp;leeren</translation>
    </message>
    <message>
        <source>%1 — WeldBench</source>
        <translation>%1 — WeldBench</translation>
    </message>
    <message>
        <source>The translation for %1 is missing.</source>
        <translation>Die Übersetzung für %1 fehlt.</translation>
    </message>
    <message>
        <source>The sample scan tjoint.pcd is not installed. Looked in:
%1</source>
        <translation>Der Beispielscan tjoint.pcd ist nicht installiert. Gesucht in:
%1</translation>
    </message>
    <message>
        <source>Open scan</source>
        <translation>Scan öffnen</translation>
    </message>
    <message>
        <source>About WeldBench</source>
        <translation>Über WeldBench</translation>
    </message>
    <message>
        <source>&lt;h3&gt;WeldBench %1&lt;/h3&gt;&lt;p&gt;A calibration and inspection workbench for robotic welding cells.&lt;/p&gt;&lt;p&gt;Lengths in millimetres, angles in degrees.&lt;/p&gt;&lt;p&gt;Qt %2, VTK %3&lt;/p&gt;</source>
        <translation>&lt;h3&gt;WeldBench %1&lt;/h3&gt;&lt;p&gt;Eine Kalibrier- und Prüfwerkbank für robotergestützte Schweißzellen.&lt;/p&gt;&lt;p&gt;Längen in Millimetern, Winkel in Grad.&lt;/p&gt;&lt;p&gt;Qt %2, VTK %3&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Scaling %1 to millimetres…</source>
        <translation>%1 wird auf Millimeter skaliert…</translation>
    </message>
    <message>
        <source>Loading %1…</source>
        <translation>%1 wird geladen…</translation>
    </message>
    <message>
        <source>Loaded %1 in %2 s</source>
        <translation>%1 in %2 s geladen</translation>
    </message>
    <message>
        <source>Could not open %1: %2</source>
        <translation>%1 konnte nicht geöffnet werden: %2</translation>
    </message>
    <message>
        <source>Could not open %1</source>
        <translation>%1 konnte nicht geöffnet werden</translation>
    </message>
    <message>
        <source>Could not open %1.</source>
        <translation>%1 konnte nicht geöffnet werden.</translation>
    </message>
    <message>
        <source>The scan shown before stays open.</source>
        <translation>Der bisher angezeigte Scan bleibt geöffnet.</translation>
    </message>
    <message>
        <source>Loading %1 cancelled</source>
        <translation>Laden von %1 abgebrochen</translation>
    </message>
    <message>
        <source>Save recipe</source>
        <translation>Rezept speichern</translation>
    </message>
    <message>
        <source>Recipes (*.json);;All files (*)</source>
        <translation>Rezepte (*.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Saved the recipe to %1</source>
        <translation>Rezept in %1 gespeichert</translation>
    </message>
    <message>
        <source>Save &amp;recipe…</source>
        <translation>&amp;Rezept speichern…</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <source>Workbench</source>
        <translation>Werkbank</translation>
    </message>
    <message>
        <source>&amp;Export robot program…</source>
        <translation>Roboterprogramm &amp;exportieren…</translation>
    </message>
    <message>
        <source>&amp;Hand-eye calibration…</source>
        <translation>&amp;Hand-Auge-Kalibrierung…</translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation>&amp;Werkzeuge</translation>
    </message>
    <message>
        <source>Hand-eye calibration</source>
        <translation>Hand-Auge-Kalibrierung</translation>
    </message>
    <message>
        <source>&amp;Plan weld paths…</source>
        <translation>Schweißbahnen &amp;planen…</translation>
    </message>
    <message>
        <source>&amp;User frame from cone blocks…</source>
        <translation>&amp;Benutzerkoordinatensystem aus Kegelblöcken…</translation>
    </message>
    <message>
        <source>&amp;T-joint inspection…</source>
        <translation>&amp;T-Stoß-Prüfung…</translation>
    </message>
    <message>
        <source>Weld path planning</source>
        <translation>Schweißbahnplanung</translation>
    </message>
    <message>
        <source>User frame from cone blocks</source>
        <translation>Benutzerkoordinatensystem aus Kegelblöcken</translation>
    </message>
    <message>
        <source>T-joint inspection</source>
        <translation>T-Stoß-Prüfung</translation>
    </message>
    <message>
        <source>Pipe &amp;intersection…</source>
        <translation>Rohr&amp;verschneidung…</translation>
    </message>
    <message>
        <source>&amp;Groove planning…</source>
        <translation>&amp;Fugenplanung…</translation>
    </message>
    <message>
        <source>&amp;Mouse and keys…</source>
        <translation>&amp;Maus und Tasten…</translation>
    </message>
    <message>
        <source>&amp;Quick start</source>
        <translation>&amp;Schnellstart</translation>
    </message>
    <message>
        <source>Opens the README: %1</source>
        <translation>Öffnet die README: %1</translation>
    </message>
    <message>
        <source>The README is not installed. Looked in:
%1</source>
        <translation>Die README ist nicht installiert. Gesucht in:
%1</translation>
    </message>
    <message>
        <source>Left drag</source>
        <translation>Ziehen mit links</translation>
    </message>
    <message>
        <source>Rotate</source>
        <translation>Drehen</translation>
    </message>
    <message>
        <source>Shift + left drag, or middle drag</source>
        <translation>Umschalt + Ziehen mit links oder Ziehen mit der mittleren Taste</translation>
    </message>
    <message>
        <source>Pan</source>
        <translation>Verschieben</translation>
    </message>
    <message>
        <source>Right drag, or the wheel</source>
        <translation>Ziehen mit rechts oder das Mausrad</translation>
    </message>
    <message>
        <source>Zoom</source>
        <translation>Zoomen</translation>
    </message>
    <message>
        <source>Ctrl + left drag</source>
        <translation>Strg + Ziehen mit links</translation>
    </message>
    <message>
        <source>Roll about the viewing direction</source>
        <translation>Um die Blickrichtung rollen</translation>
    </message>
    <message>
        <source>Ctrl + Shift + left drag</source>
        <translation>Strg + Umschalt + Ziehen mit links</translation>
    </message>
    <message>
        <source>Click a point</source>
        <translation>Klick auf einen Punkt</translation>
    </message>
    <message>
        <source>Its coordinates; a second click adds the distance</source>
        <translation>Seine Koordinaten; ein zweiter Klick fügt den Abstand hinzu</translation>
    </message>
    <message>
        <source>Esc</source>
        <translation>Esc</translation>
    </message>
    <message>
        <source>Clears the picked points</source>
        <translation>Löscht die gewählten Punkte</translation>
    </message>
    <message>
        <source>In the 3-D view</source>
        <translation>In der 3D-Ansicht</translation>
    </message>
    <message>
        <source>Shortcuts</source>
        <translation>Tastenkürzel</translation>
    </message>
    <message>
        <source> or </source>
        <translation> oder </translation>
    </message>
    <message>
        <source>Mouse and keys</source>
        <translation>Maus und Tasten</translation>
    </message>
    <message>
        <source>&amp;Match to CAD…</source>
        <translation>Mit CAD &amp;abgleichen…</translation>
    </message>
    <message>
        <source>Save &amp;layer as cloud…</source>
        <translation>&amp;Layer als Punktwolke speichern…</translation>
    </message>
    <message>
        <source>Writes the selected layer&apos;s points with the scan&apos;s fields as a PCD or PLY file</source>
        <translation>Schreibt die Punkte des gewählten Layers mit den Feldern des Scans als PCD- oder PLY-Datei</translation>
    </message>
    <message>
        <source>%1 not opened; the layers of %2 stay.</source>
        <translation>%1 nicht geöffnet; die Layer von %2 bleiben.</translation>
    </message>
    <message>
        <source>Open %1 and drop the 1 layer of %2?</source>
        <translation>%1 öffnen und den 1 Layer von %2 verwerfen?</translation>
    </message>
    <message>
        <source>Open %1 and drop the %2 layers of %3?</source>
        <translation>%1 öffnen und die %2 Layer von %3 verwerfen?</translation>
    </message>
    <message>
        <source>Open another scan</source>
        <translation>Anderen Scan öffnen</translation>
    </message>
    <message>
        <source>Applied stages and recipe results are not kept with the new scan. Save them first (File &gt; Save layer as cloud…, or a session) to keep them.</source>
        <translation>Angewendete Stufen und Rezeptergebnisse werden mit dem neuen Scan nicht behalten. Speichern Sie sie vorher (Datei &gt; Layer als Punktwolke speichern… oder eine Sitzung), um sie zu behalten.</translation>
    </message>
    <message>
        <source>&amp;Find weld seam in image…</source>
        <translation>Schweißnaht im B&amp;ild finden…</translation>
    </message>
    <message>
        <source>The segmentation network on a camera image: the weld&apos;s mask, its skeleton and, with the frame&apos;s cloud, the seam&apos;s 3-D points</source>
        <translation>Das Segmentierungsnetz auf einem Kamerabild: die Maske der Naht, ihr Skelett und, mit der Punktwolke des Frames, die 3-D-Punkte der Naht</translation>
    </message>
    <message>
        <source>Find weld seam in image</source>
        <translation>Schweißnaht im Bild finden</translation>
    </message>
    <message>
        <source>Open frame</source>
        <translation>Frame öffnen</translation>
    </message>
    <message>
        <source>Frames and stereo pairs (*.png *.pcd *.yaml *.tif *.tiff);;All files (*)</source>
        <translation>Frames und Stereopaare (*.png *.pcd *.yaml *.tif *.tiff);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>The frame&apos;s image</source>
        <translation>Das Bild des Frames</translation>
    </message>
    <message>
        <source>Images (*.png *.tif *.tiff *.jpg *.bmp);;All files (*)</source>
        <translation>Bilder (*.png *.tif *.tiff *.jpg *.bmp);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>The frame&apos;s organised cloud or depth image</source>
        <translation>Die organisierte Punktwolke oder das Tiefenbild des Frames</translation>
    </message>
    <message>
        <source>Organised clouds and depth images (*.pcd *.png *.tif *.tiff);;All files (*)</source>
        <translation>Organisierte Punktwolken und Tiefenbilder (*.pcd *.png *.tif *.tiff);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>The frame&apos;s intrinsics</source>
        <translation>Die Intrinsik des Frames</translation>
    </message>
    <message>
        <source>Intrinsics (*.yaml *.yml *.xml *.json);;All files (*)</source>
        <translation>Intrinsik (*.yaml *.yml *.xml *.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>%1 not opened: a part of the frame was not found by name (NAME.png, NAME.pcd or NAME_depth.png, NAME.yaml) and none was chosen.</source>
        <translation>%1 nicht geöffnet: Ein Teil des Frames wurde nicht über den Namen gefunden (NAME.png, NAME.pcd oder NAME_depth.png, NAME.yaml), und keiner wurde gewählt.</translation>
    </message>
    <message>
        <source>P&amp;roduction records…</source>
        <translation>P&amp;roduktionsdaten…</translation>
    </message>
    <message>
        <source>Control charts of the inspections a production job recorded: trends, run rules and capability</source>
        <translation>Regelkarten der Prüfungen, die ein Produktionsauftrag aufgezeichnet hat: Trends, Regeln und Prozessfähigkeit</translation>
    </message>
    <message>
        <source>Production records</source>
        <translation>Produktionsdaten</translation>
    </message>
    <message>
        <source>S&amp;eam from images…</source>
        <translation>&amp;Naht aus Bildern…</translation>
    </message>
    <message>
        <source>The seam of a camera frame: edges and edge chains in the image, lifted to 3-D through the frame&apos;s organised cloud, and the B-spline through them</source>
        <translation>Die Naht eines Kamera-Frames: Kanten und Kantenketten im Bild, über die organisierte Punktwolke des Frames in 3-D gehoben, und der B-Spline durch sie</translation>
    </message>
    <message>
        <source>Seam from images</source>
        <translation>Naht aus Bildern</translation>
    </message>
    <message>
        <source>Save &amp;job…</source>
        <translation>&amp;Auftrag speichern…</translation>
    </message>
    <message>
        <source>The T-joint inspection&apos;s settings and this recipe as a production job for weldbench-cli run-job and watch</source>
        <translation>Die Einstellungen der T-Stoß-Prüfung und dieses Rezept als Produktionsauftrag für weldbench-cli run-job und watch</translation>
    </message>
</context>
<context>
    <name>wb::Params</name>
    <message>
        <source>Normals</source>
        <translation>Normalen</translation>
    </message>
    <message>
        <source>Estimates a surface normal at every point, oriented towards the viewpoint.</source>
        <translation>Schätzt an jedem Punkt eine Flächennormale, zum Blickpunkt ausgerichtet.</translation>
    </message>
    <message>
        <source>Neighbours</source>
        <translation>Nachbarn</translation>
    </message>
    <message>
        <source>How many nearest neighbours each normal is fitted to (when radius is 0).</source>
        <translation>An wie viele nächste Nachbarn jede Normale angepasst wird (bei Radius 0).</translation>
    </message>
    <message>
        <source>Radius</source>
        <translation>Radius</translation>
    </message>
    <message>
        <source>When above 0, fit each normal to every neighbour within this distance.</source>
        <translation>Wenn größer als 0: jede Normale an alle Nachbarn innerhalb dieses Abstands anpassen.</translation>
    </message>
    <message>
        <source>Viewpoint</source>
        <translation>Blickpunkt</translation>
    </message>
    <message>
        <source>Normals are flipped to face this point (the camera; the origin of a scan).</source>
        <translation>Normalen werden zu diesem Punkt hin gedreht (die Kamera; der Ursprung eines Scans).</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>Methode</translation>
    </message>
    <message>
        <source>fast: our parallel loop, cancellable; pcl: pcl::NormalEstimationOMP (for comparison).</source>
        <translation>fast: unsere parallele, abbrechbare Schleife; pcl: pcl::NormalEstimationOMP (zum Vergleich).</translation>
    </message>
    <message>
        <source>Crop box</source>
        <translation>Zuschneidebox</translation>
    </message>
    <message>
        <source>Keeps the points inside an oriented box.</source>
        <translation>Behält die Punkte innerhalb einer orientierten Box.</translation>
    </message>
    <message>
        <source>Box minimum</source>
        <translation>Box-Minimum</translation>
    </message>
    <message>
        <source>Lower corner of the box, in the box&apos;s frame.</source>
        <translation>Untere Ecke der Box, im Koordinatensystem der Box.</translation>
    </message>
    <message>
        <source>Box maximum</source>
        <translation>Box-Maximum</translation>
    </message>
    <message>
        <source>Upper corner of the box, in the box&apos;s frame.</source>
        <translation>Obere Ecke der Box, im Koordinatensystem der Box.</translation>
    </message>
    <message>
        <source>Box pose</source>
        <translation>Box-Pose</translation>
    </message>
    <message>
        <source>The box&apos;s frame in cloud coordinates (cloud_T_box, 4x4 row-major, rigid).</source>
        <translation>Das Koordinatensystem der Box in Wolkenkoordinaten (cloud_T_box, 4x4 zeilenweise, starr).</translation>
    </message>
    <message>
        <source>Keep outside</source>
        <translation>Außen behalten</translation>
    </message>
    <message>
        <source>Keep the points outside the box instead of inside.</source>
        <translation>Die Punkte außerhalb der Box behalten statt innerhalb.</translation>
    </message>
    <message>
        <source>Pass-through</source>
        <translation>Durchlassfilter</translation>
    </message>
    <message>
        <source>Keeps the points whose field value lies between the limits.</source>
        <translation>Behält die Punkte, deren Feldwert zwischen den Grenzen liegt.</translation>
    </message>
    <message>
        <source>Field</source>
        <translation>Feld</translation>
    </message>
    <message>
        <source>The field to cut: x, y, z, intensity, r, g, b or normal_x/y/z.</source>
        <translation type="vanished">Das zu schneidende Feld: x, y, z, intensity, r, g, b oder normal_x/y/z.</translation>
    </message>
    <message>
        <source>Minimum</source>
        <translation>Minimum</translation>
    </message>
    <message>
        <source>Lower limit (inclusive), in the field&apos;s unit.</source>
        <translation>Untere Grenze (einschließlich), in der Einheit des Felds.</translation>
    </message>
    <message>
        <source>Maximum</source>
        <translation>Maximum</translation>
    </message>
    <message>
        <source>Upper limit (inclusive), in the field&apos;s unit.</source>
        <translation>Obere Grenze (einschließlich), in der Einheit des Felds.</translation>
    </message>
    <message>
        <source>Keep the points outside the limits instead of inside.</source>
        <translation>Die Punkte außerhalb der Grenzen behalten statt innerhalb.</translation>
    </message>
    <message>
        <source>Radius outlier removal</source>
        <translation>Radius-Ausreißerfilter</translation>
    </message>
    <message>
        <source>Removes points with too few neighbours within a radius.</source>
        <translation>Entfernt Punkte mit zu wenigen Nachbarn innerhalb eines Radius.</translation>
    </message>
    <message>
        <source>Neighbours are counted within this distance.</source>
        <translation>Nachbarn werden innerhalb dieses Abstands gezählt.</translation>
    </message>
    <message>
        <source>Minimum neighbours</source>
        <translation>Mindestanzahl Nachbarn</translation>
    </message>
    <message>
        <source>A point with fewer other points within the radius is removed.</source>
        <translation>Ein Punkt mit weniger anderen Punkten im Radius wird entfernt.</translation>
    </message>
    <message>
        <source>fast: parallel neighbour search; pcl: pcl::RadiusOutlierRemoval (for comparison).</source>
        <translation>fast: parallele Nachbarsuche; pcl: pcl::RadiusOutlierRemoval (zum Vergleich).</translation>
    </message>
    <message>
        <source>Statistical outlier removal</source>
        <translation>Statistischer Ausreißerfilter</translation>
    </message>
    <message>
        <source>Removes points whose mean distance to their k nearest neighbours is unusually large.</source>
        <translation>Entfernt Punkte, deren mittlerer Abstand zu ihren k nächsten Nachbarn ungewöhnlich groß ist.</translation>
    </message>
    <message>
        <source>How many nearest neighbours each point&apos;s mean distance is taken over.</source>
        <translation>Über wie viele nächste Nachbarn der mittlere Abstand jedes Punkts gebildet wird.</translation>
    </message>
    <message>
        <source>Standard deviations</source>
        <translation>Standardabweichungen</translation>
    </message>
    <message>
        <source>A point is removed when its mean distance exceeds the mean of all by this many standard deviations.</source>
        <translation>Ein Punkt wird entfernt, wenn sein mittlerer Abstand den Mittelwert aller um so viele Standardabweichungen übersteigt.</translation>
    </message>
    <message>
        <source>fast: parallel neighbour search; pcl: pcl::StatisticalOutlierRemoval (for comparison).</source>
        <translation>fast: parallele Nachbarsuche; pcl: pcl::StatisticalOutlierRemoval (zum Vergleich).</translation>
    </message>
    <message>
        <source>Voxel grid</source>
        <translation>Voxelgitter</translation>
    </message>
    <message>
        <source>Replaces the points in each cubic voxel by their centroid.</source>
        <translation>Ersetzt die Punkte in jedem würfelförmigen Voxel durch ihren Schwerpunkt.</translation>
    </message>
    <message>
        <source>Voxel size</source>
        <translation>Voxelgröße</translation>
    </message>
    <message>
        <source>Edge length of the cubic voxels.</source>
        <translation>Kantenlänge der würfelförmigen Voxel.</translation>
    </message>
    <message>
        <source>Minimum points per voxel</source>
        <translation>Mindestpunkte pro Voxel</translation>
    </message>
    <message>
        <source>Voxels holding fewer points are dropped.</source>
        <translation>Voxel mit weniger Punkten werden verworfen.</translation>
    </message>
    <message>
        <source>fast: a hash of occupied voxels; pcl: pcl::VoxelGrid (for comparison). Same voxels.</source>
        <translation>fast: eine Hashtabelle der belegten Voxel; pcl: pcl::VoxelGrid (zum Vergleich). Gleiche Voxel.</translation>
    </message>
    <message>
        <source>RANSAC plane</source>
        <translation>RANSAC-Ebene</translation>
    </message>
    <message>
        <source>Finds the dominant plane and keeps its inliers or the other points.</source>
        <translation>Findet die dominante Ebene und behält ihre Inlier oder die übrigen Punkte.</translation>
    </message>
    <message>
        <source>Distance threshold</source>
        <translation>Abstandsschwelle</translation>
    </message>
    <message>
        <source>Points this close to the plane are its inliers.</source>
        <translation type="vanished">Punkte, die so nah an der Ebene liegen, sind ihre Inlier.</translation>
    </message>
    <message>
        <source>Maximum iterations</source>
        <translation>Maximale Iterationen</translation>
    </message>
    <message>
        <source>Upper limit on the plane hypotheses drawn (fewer when the plane is clear).</source>
        <translation type="vanished">Obergrenze der gezogenen Ebenenhypothesen (weniger, wenn die Ebene eindeutig ist).</translation>
    </message>
    <message>
        <source>Keep</source>
        <translation>Behalten</translation>
    </message>
    <message>
        <source>inliers: keep the plane&apos;s points; outliers: remove the plane.</source>
        <translation type="vanished">inliers: die Punkte der Ebene behalten; outliers: die Ebene entfernen.</translation>
    </message>
    <message>
        <source>fast: subset scoring, early stop and least-squares refinement; pcl: pcl::SACSegmentation as the papers use it (for comparison).</source>
        <translation>fast: Bewertung auf Teilmengen, früher Abbruch und Verfeinerung nach kleinsten Quadraten; pcl: pcl::SACSegmentation wie in den Veröffentlichungen (zum Vergleich).</translation>
    </message>
    <message>
        <source>Random seed</source>
        <translation>Zufallsstartwert</translation>
    </message>
    <message>
        <source>Seed of the random sampling; the same seed gives the same plane.</source>
        <translation type="vanished">Startwert der Zufallsauswahl; derselbe Startwert ergibt dieselbe Ebene.</translation>
    </message>
    <message>
        <source>The plane&apos;s normal points towards this side (the camera), so distances are signed.</source>
        <translation>Die Normale der Ebene zeigt zu dieser Seite (der Kamera), daher haben Abstände ein Vorzeichen.</translation>
    </message>
    <message>
        <source>Robot program export</source>
        <translation>Roboterprogramm-Export</translation>
    </message>
    <message>
        <source>Writes a plan as a robot program with approach and retreat moves, arc on/off around arc welds and an arc spot at spot welds.</source>
        <translation>Schreibt einen Plan als Roboterprogramm mit An- und Abfahrbewegungen, Lichtbogen ein/aus um Lichtbogennähte und einem Heftpunkt an Punktnähten.</translation>
    </message>
    <message>
        <source>Program name</source>
        <translation>Programmname</translation>
    </message>
    <message>
        <source>Program name; empty = the output file name. Sanitised to the controller&apos;s rules (characters, length).</source>
        <translation>Programmname; leer = Name der Ausgabedatei. Wird an die Regeln der Steuerung angepasst (Zeichen, Länge).</translation>
    </message>
    <message>
        <source>Approach distance</source>
        <translation>Anfahrabstand</translation>
    </message>
    <message>
        <source>Approach and retreat points lie this far from the first and last pose of each weld, along the tool&apos;s -Z.</source>
        <translation>An- und Abfahrpunkte liegen so weit von der ersten und letzten Pose jeder Naht entfernt, entlang der -Z-Achse des Werkzeugs.</translation>
    </message>
    <message>
        <source>Travel speed</source>
        <translation>Verfahrgeschwindigkeit</translation>
    </message>
    <message>
        <source>Speed of the linear approach and retreat moves.</source>
        <translation>Geschwindigkeit der linearen An- und Abfahrbewegungen.</translation>
    </message>
    <message>
        <source>Joint speed</source>
        <translation>Achsgeschwindigkeit</translation>
    </message>
    <message>
        <source>Speed of the joint moves to the approach points, in percent.</source>
        <translation>Geschwindigkeit der Achsbewegungen zu den Anfahrpunkten, in Prozent.</translation>
    </message>
    <message>
        <source>Spot time</source>
        <translation>Punktzeit</translation>
    </message>
    <message>
        <source>Arc-on dwell of a spot weld.</source>
        <translation>Lichtbogen-Verweilzeit eines Punktschweißes.</translation>
    </message>
    <message>
        <source>Weld blending</source>
        <translation>Überschleifen</translation>
    </message>
    <message>
        <source>Corner blending between the inner poses of an arc weld (ABB zone, KUKA C_DIS, UR blend radius; Fanuc CNT100, Yaskawa PL=1); 0 = stop at every pose.</source>
        <translation>Überschleifen zwischen den inneren Posen einer Lichtbogennaht (ABB zone, KUKA C_DIS, UR-Blendradius; Fanuc CNT100, Yaskawa PL=1); 0 = an jeder Pose anhalten.</translation>
    </message>
    <message>
        <source>Tool number</source>
        <translation>Werkzeugnummer</translation>
    </message>
    <message>
        <source>Fanuc UT / Yaskawa TOOL number that holds the plan&apos;s tool on the controller.</source>
        <translation>Fanuc-UT- / Yaskawa-TOOL-Nummer, unter der das Werkzeug des Plans in der Steuerung liegt.</translation>
    </message>
    <message>
        <source>User frame</source>
        <translation>Benutzerkoordinatensystem</translation>
    </message>
    <message>
        <source>Fanuc UF / Yaskawa USER number that holds the plan&apos;s frame; 0 = write the poses in the robot base frame.</source>
        <translation>Fanuc-UF- / Yaskawa-USER-Nummer, unter der das Koordinatensystem des Plans liegt; 0 = Posen im Roboterbasis-System schreiben.</translation>
    </message>
    <message>
        <source>Weld schedule</source>
        <translation>Schweißprogramm</translation>
    </message>
    <message>
        <source>Fanuc Arc Start[n], Yaskawa ASF#/AEF#(n), ABB arcdata schedule.</source>
        <translation>Fanuc Arc Start[n], Yaskawa ASF#/AEF#(n), ABB-arcdata-Programm.</translation>
    </message>
    <message>
        <source>Arc output</source>
        <translation>Lichtbogen-Ausgang</translation>
    </message>
    <message>
        <source>Digital output that switches the arc in the KUKA ($OUT[n]) and UR (standard digital out n) programs.</source>
        <translation>Digitalausgang, der den Lichtbogen in den KUKA- ($OUT[n]) und UR-Programmen (standard digital out n) schaltet.</translation>
    </message>
    <message>
        <source>KUKA S</source>
        <translation>KUKA S</translation>
    </message>
    <message>
        <source>KUKA Status of the PTP approach points (LIN ignores S and T).</source>
        <translation>KUKA-Status der PTP-Anfahrpunkte (LIN ignoriert S und T).</translation>
    </message>
    <message>
        <source>KUKA T</source>
        <translation>KUKA T</translation>
    </message>
    <message>
        <source>KUKA Turn of the PTP approach points.</source>
        <translation>KUKA-Turn der PTP-Anfahrpunkte.</translation>
    </message>
    <message>
        <source>Fanuc CONFIG</source>
        <translation>Fanuc CONFIG</translation>
    </message>
    <message>
        <source>Fanuc configuration string of every position.</source>
        <translation>Fanuc-Konfigurationsstring jeder Position.</translation>
    </message>
    <message>
        <source>Yaskawa RCONF</source>
        <translation>Yaskawa RCONF</translation>
    </message>
    <message>
        <source>Yaskawa ///RCONF values (0/1, comma separated).</source>
        <translation>Yaskawa-///RCONF-Werte (0/1, durch Kommas getrennt).</translation>
    </message>
    <message>
        <source>Tool mass</source>
        <translation>Werkzeugmasse</translation>
    </message>
    <message>
        <source>Torch mass in the ABB tooldata (centre of gravity half way to the TCP).</source>
        <translation>Brennermasse in den ABB-tooldata (Schwerpunkt auf halbem Weg zum TCP).</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>Datum</translation>
    </message>
    <message>
        <source>Date written into JBI and Fanuc headers, YYYY-MM-DD HH:MM; empty = now.</source>
        <translation>Datum im Kopf von JBI- und Fanuc-Dateien, JJJJ-MM-TT HH:MM; leer = jetzt.</translation>
    </message>
    <message>
        <source>Euclidean clusters</source>
        <translation>Euklidische Cluster</translation>
    </message>
    <message>
        <source>Splits the points into clusters separated by gaps and keeps the clusters of the given sizes.</source>
        <translation>Teilt die Punkte in durch Lücken getrennte Cluster und behält die Cluster der angegebenen Größen.</translation>
    </message>
    <message>
        <source>Gap</source>
        <translation>Lücke</translation>
    </message>
    <message>
        <source>Points closer than this belong to the same cluster.</source>
        <translation>Punkte, die näher beieinander liegen, gehören zum selben Cluster.</translation>
    </message>
    <message>
        <source>Minimum size</source>
        <translation>Mindestgröße</translation>
    </message>
    <message>
        <source>Clusters with fewer points are dropped.</source>
        <translation>Cluster mit weniger Punkten werden verworfen.</translation>
    </message>
    <message>
        <source>Maximum size</source>
        <translation>Höchstgröße</translation>
    </message>
    <message>
        <source>Clusters with more points are dropped.</source>
        <translation>Cluster mit mehr Punkten werden verworfen.</translation>
    </message>
    <message>
        <source>Region growing</source>
        <translation>Regionenwachstum</translation>
    </message>
    <message>
        <source>Splits the points into smooth surfaces (e.g. the plates of a joint).</source>
        <translation>Teilt die Punkte in glatte Flächen (z. B. die Bleche eines Stoßes).</translation>
    </message>
    <message>
        <source>Neighbours each point is compared with (and normals are fitted to).</source>
        <translation>Nachbarn, mit denen jeder Punkt verglichen wird (und an die Normalen angepasst werden).</translation>
    </message>
    <message>
        <source>Smoothness</source>
        <translation>Glattheit</translation>
    </message>
    <message>
        <source>Largest angle between neighbouring normals within one region.</source>
        <translation>Größter Winkel zwischen benachbarten Normalen innerhalb einer Region.</translation>
    </message>
    <message>
        <source>Curvature</source>
        <translation>Krümmung</translation>
    </message>
    <message>
        <source>Points of higher curvature join a region but do not grow it further (PCL&apos;s curvature, at most 1/3; tested only when normals are estimated here).</source>
        <translation>Punkte mit höherer Krümmung kommen zu einer Region, lassen sie aber nicht weiter wachsen (Krümmung nach PCL, höchstens 1/3; nur geprüft, wenn die Normalen hier geschätzt werden).</translation>
    </message>
    <message>
        <source>Regions with fewer points are dropped.</source>
        <translation>Regionen mit weniger Punkten werden verworfen.</translation>
    </message>
    <message>
        <source>Regions with more points are dropped.</source>
        <translation>Regionen mit mehr Punkten werden verworfen.</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>Startwert</translation>
    </message>
    <message>
        <source>Random seed: the same seed gives the same scan.</source>
        <translation>Zufallsstartwert: derselbe Startwert ergibt denselben Scan.</translation>
    </message>
    <message>
        <source>Range noise</source>
        <translation>Entfernungsrauschen</translation>
    </message>
    <message>
        <source>Standard deviation of the Gaussian noise along each viewing ray.</source>
        <translation>Standardabweichung des Gaußschen Rauschens entlang jedes Sehstrahls.</translation>
    </message>
    <message>
        <source>Outlier fraction</source>
        <translation>Ausreißeranteil</translation>
    </message>
    <message>
        <source>Fraction of the returns moved along their ray, in front of or behind the surface (a tenth of them far away).</source>
        <translation>Anteil der Messpunkte, die entlang ihres Strahls vor oder hinter die Fläche verschoben werden (ein Zehntel davon weit weg).</translation>
    </message>
    <message>
        <source>Point spacing</source>
        <translation>Punktabstand</translation>
    </message>
    <message>
        <source>Pixel footprint at the working distance (the papers&apos; scanners: 0.1-0.2 mm).</source>
        <translation>Pixelgröße im Arbeitsabstand (die Scanner der Veröffentlichungen: 0,1–0,2 mm).</translation>
    </message>
    <message>
        <source>Working distance</source>
        <translation>Arbeitsabstand</translation>
    </message>
    <message>
        <source>Distance from the camera to the point it looks at.</source>
        <translation>Abstand von der Kamera zum anvisierten Punkt.</translation>
    </message>
    <message>
        <source>Field of view width</source>
        <translation>Sichtfeldbreite</translation>
    </message>
    <message>
        <source>Width of the image at the working distance (along the image rows); 0 = fit the part.</source>
        <translation>Bildbreite im Arbeitsabstand (entlang der Bildzeilen); 0 = an das Teil anpassen.</translation>
    </message>
    <message>
        <source>Field of view height</source>
        <translation>Sichtfeldhöhe</translation>
    </message>
    <message>
        <source>Height of the image at the working distance (along the image columns); 0 = fit the part.</source>
        <translation>Bildhöhe im Arbeitsabstand (entlang der Bildspalten); 0 = an das Teil anpassen.</translation>
    </message>
    <message>
        <source>View tilt</source>
        <translation>Blickneigung</translation>
    </message>
    <message>
        <source>Angle between the optical axis and the part&apos;s vertical.</source>
        <translation>Winkel zwischen der optischen Achse und der Senkrechten des Teils.</translation>
    </message>
    <message>
        <source>View azimuth</source>
        <translation>Blickazimut</translation>
    </message>
    <message>
        <source>Direction (from the part&apos;s +x, about its +z) from which the tilted camera looks.</source>
        <translation>Richtung (von +x des Teils, um seine +z-Achse), aus der die geneigte Kamera blickt.</translation>
    </message>
    <message>
        <source>Table</source>
        <translation>Tisch</translation>
    </message>
    <message>
        <source>A table plane below the part.</source>
        <translation>Eine Tischebene unter dem Teil.</translation>
    </message>
    <message>
        <source>Table gap</source>
        <translation>Tischabstand</translation>
    </message>
    <message>
        <source>Gap between the part&apos;s underside and the table (a fixture, support blocks).</source>
        <translation>Abstand zwischen der Unterseite des Teils und dem Tisch (eine Vorrichtung, Auflageblöcke).</translation>
    </message>
    <message>
        <source>Random pose</source>
        <translation>Zufällige Pose</translation>
    </message>
    <message>
        <source>Give the scan in the camera frame of a randomly rolled, slightly jittered camera instead of the part frame.</source>
        <translation>Den Scan im Koordinatensystem einer zufällig gerollten, leicht verwackelten Kamera statt im Teilesystem ausgeben.</translation>
    </message>
    <message>
        <source>Incidence dropout</source>
        <translation>Ausfall nach Einfallswinkel</translation>
    </message>
    <message>
        <source>Keep a return with probability cos(incidence)^power and none beyond the maximum incidence.</source>
        <translation>Einen Messpunkt mit der Wahrscheinlichkeit cos(Einfallswinkel)^Exponent behalten, jenseits des maximalen Einfallswinkels keinen.</translation>
    </message>
    <message>
        <source>Dropout power</source>
        <translation>Ausfallexponent</translation>
    </message>
    <message>
        <source>Exponent of cos(incidence) in the probability of keeping a return.</source>
        <translation>Exponent von cos(Einfallswinkel) in der Wahrscheinlichkeit, einen Messpunkt zu behalten.</translation>
    </message>
    <message>
        <source>Maximum incidence</source>
        <translation>Maximaler Einfallswinkel</translation>
    </message>
    <message>
        <source>No return where the ray meets the surface more obliquely than this.</source>
        <translation>Kein Messpunkt, wo der Strahl die Fläche schräger als dies trifft.</translation>
    </message>
    <message>
        <source>Simulated scan</source>
        <translation>Simulierter Scan</translation>
    </message>
    <message>
        <source>A deterministic scan of an analytic part, seen from one camera, with its ground truth.</source>
        <translation>Ein deterministischer Scan eines analytischen Teils aus einer Kamera, mit seinen Sollwerten.</translation>
    </message>
    <message>
        <source>Blocks</source>
        <translation>Blöcke</translation>
    </message>
    <message>
        <source>Number of cone blocks.</source>
        <translation>Anzahl der Kegelblöcke.</translation>
    </message>
    <message>
        <source>Block radius</source>
        <translation>Blockradius</translation>
    </message>
    <message>
        <source>Radius of the cylindrical blocks.</source>
        <translation>Radius der zylindrischen Blöcke.</translation>
    </message>
    <message>
        <source>Block height</source>
        <translation>Blockhöhe</translation>
    </message>
    <message>
        <source>Height of the blocks (bottom to the top face).</source>
        <translation>Höhe der Blöcke (Unterseite bis Deckfläche).</translation>
    </message>
    <message>
        <source>Cone half-angle</source>
        <translation>Kegel-Halbwinkel</translation>
    </message>
    <message>
        <source>Half of the cone&apos;s apex angle.</source>
        <translation>Halber Öffnungswinkel des Kegels.</translation>
    </message>
    <message>
        <source>Cone depth</source>
        <translation>Kegeltiefe</translation>
    </message>
    <message>
        <source>Depth of the apex below the top face.</source>
        <translation>Tiefe der Kegelspitze unter der Deckfläche.</translation>
    </message>
    <message>
        <source>Area width</source>
        <translation>Flächenbreite</translation>
    </message>
    <message>
        <source>Size along x of the area the seed places the blocks in.</source>
        <translation>Größe entlang x der Fläche, in der der Startwert die Blöcke platziert.</translation>
    </message>
    <message>
        <source>Area depth</source>
        <translation>Flächentiefe</translation>
    </message>
    <message>
        <source>Size along y of the area the seed places the blocks in.</source>
        <translation>Größe entlang y der Fläche, in der der Startwert die Blöcke platziert.</translation>
    </message>
    <message>
        <source>Block positions</source>
        <translation>Blockpositionen</translation>
    </message>
    <message>
        <source>Block centres as x,y pairs separated by &apos;;&apos; (e.g. &apos;0,0;120,10;40,90&apos;); empty = chosen from the seed in the area, forming a scalene triangle.</source>
        <translation>Blockmitten als x,y-Paare, getrennt durch &apos;;&apos; (z. B. &apos;0,0;120,10;40,90&apos;); leer = aus dem Startwert in der Fläche gewählt, als ungleichseitiges Dreieck.</translation>
    </message>
    <message>
        <source>Upper bars</source>
        <translation>Obere Stäbe</translation>
    </message>
    <message>
        <source>Number of bars in the upper layer.</source>
        <translation>Anzahl der Stäbe in der oberen Lage.</translation>
    </message>
    <message>
        <source>Lower bars</source>
        <translation>Untere Stäbe</translation>
    </message>
    <message>
        <source>Number of bars in the lower layer.</source>
        <translation>Anzahl der Stäbe in der unteren Lage.</translation>
    </message>
    <message>
        <source>Upper bar diameter</source>
        <translation>Stabdurchmesser oben</translation>
    </message>
    <message>
        <source>Diameter of the upper bars.</source>
        <translation>Durchmesser der oberen Stäbe.</translation>
    </message>
    <message>
        <source>Lower bar diameter</source>
        <translation>Stabdurchmesser unten</translation>
    </message>
    <message>
        <source>Diameter of the lower bars.</source>
        <translation>Durchmesser der unteren Stäbe.</translation>
    </message>
    <message>
        <source>Upper bar spacing</source>
        <translation>Stababstand oben</translation>
    </message>
    <message>
        <source>Distance between neighbouring upper bars.</source>
        <translation>Abstand benachbarter oberer Stäbe.</translation>
    </message>
    <message>
        <source>Lower bar spacing</source>
        <translation>Stababstand unten</translation>
    </message>
    <message>
        <source>Distance between neighbouring lower bars.</source>
        <translation>Abstand benachbarter unterer Stäbe.</translation>
    </message>
    <message>
        <source>Overhang</source>
        <translation>Überstand</translation>
    </message>
    <message>
        <source>How far each bar reaches beyond its outermost crossing.</source>
        <translation>Wie weit jeder Stab über seine äußerste Kreuzung hinausragt.</translation>
    </message>
    <message>
        <source>Crossing angle</source>
        <translation>Kreuzungswinkel</translation>
    </message>
    <message>
        <source>Angle between the upper and the lower bars, seen from above.</source>
        <translation>Winkel zwischen oberen und unteren Stäben, von oben gesehen.</translation>
    </message>
    <message>
        <source>Gaps</source>
        <translation>Spaltmaße</translation>
    </message>
    <message>
        <source>Gap at each crossing, comma-separated, upper bar by upper bar (for each upper bar its gaps over the lower bars in order); they must change linearly along an upper bar. Empty = chosen from the seed, some under 2 mm and some over.</source>
        <translation>Spalt an jeder Kreuzung, durch Kommas getrennt, oberer Stab für oberer Stab (je oberem Stab seine Spalte über den unteren Stäben der Reihe nach); entlang eines oberen Stabs müssen sie sich linear ändern. Leer = aus dem Startwert gewählt, teils unter 2 mm, teils darüber.</translation>
    </message>
    <message>
        <source>Support block size</source>
        <translation>Auflageblockgröße</translation>
    </message>
    <message>
        <source>Side of the square support blocks under both ends of every lower bar (their height is table_gap_mm).</source>
        <translation>Seitenlänge der quadratischen Auflageblöcke unter beiden Enden jedes unteren Stabs (ihre Höhe ist table_gap_mm).</translation>
    </message>
    <message>
        <source>Main pipe radius</source>
        <translation>Hauptrohrradius</translation>
    </message>
    <message>
        <source>Outer radius R of the main (horizontal) pipe.</source>
        <translation>Außenradius R des (waagerechten) Hauptrohrs.</translation>
    </message>
    <message>
        <source>Branch pipe radius</source>
        <translation>Abzweigrohrradius</translation>
    </message>
    <message>
        <source>Outer radius r &lt;= R of the branch (vertical) pipe.</source>
        <translation>Außenradius r &lt;= R des (senkrechten) Abzweigrohrs.</translation>
    </message>
    <message>
        <source>Main pipe length</source>
        <translation>Hauptrohrlänge</translation>
    </message>
    <message>
        <source>Length of the main pipe (closed ends).</source>
        <translation>Länge des Hauptrohrs (geschlossene Enden).</translation>
    </message>
    <message>
        <source>Branch pipe length</source>
        <translation>Abzweigrohrlänge</translation>
    </message>
    <message>
        <source>Height of the branch pipe&apos;s closed end above the main pipe&apos;s axis.</source>
        <translation>Höhe des geschlossenen Endes des Abzweigrohrs über der Achse des Hauptrohrs.</translation>
    </message>
    <message>
        <source>Weld length</source>
        <translation>Nahtlänge</translation>
    </message>
    <message>
        <source>Length of the plates and of the weld along the joint.</source>
        <translation>Länge der Bleche und der Naht entlang des Stoßes.</translation>
    </message>
    <message>
        <source>Base plate width</source>
        <translation>Grundblechbreite</translation>
    </message>
    <message>
        <source>Width of the base plate across the joint (the rib stands in its middle).</source>
        <translation>Breite des Grundblechs quer zum Stoß (der Steg steht in der Mitte).</translation>
    </message>
    <message>
        <source>Base plate thickness</source>
        <translation>Grundblechdicke</translation>
    </message>
    <message>
        <source>Thickness of the base plate.</source>
        <translation>Dicke des Grundblechs.</translation>
    </message>
    <message>
        <source>Rib plate height</source>
        <translation>Stegblechhöhe</translation>
    </message>
    <message>
        <source>Height of the rib plate above the base, along the rib.</source>
        <translation>Höhe des Stegblechs über dem Grundblech, entlang des Stegs.</translation>
    </message>
    <message>
        <source>Rib plate thickness</source>
        <translation>Stegblechdicke</translation>
    </message>
    <message>
        <source>Thickness of the rib plate.</source>
        <translation>Dicke des Stegblechs.</translation>
    </message>
    <message>
        <source>Welding angle</source>
        <translation>Schweißwinkel</translation>
    </message>
    <message>
        <source>Angle between the rib and the base on the weld side (90 = square joint).</source>
        <translation>Winkel zwischen Steg und Grundblech auf der Nahtseite (90 = rechtwinkliger Stoß).</translation>
    </message>
    <message>
        <source>Leg height</source>
        <translation>Schenkelhöhe</translation>
    </message>
    <message>
        <source>Leg height h at the start of the weld: root line to the toe on the rib, along the rib.</source>
        <translation>Schenkelhöhe h am Nahtanfang: von der Wurzellinie bis zum Nahtübergang am Steg, entlang des Stegs.</translation>
    </message>
    <message>
        <source>Leg width</source>
        <translation>Schenkelbreite</translation>
    </message>
    <message>
        <source>Leg width b at the start of the weld: root line to the toe on the base, along the base.</source>
        <translation>Schenkelbreite b am Nahtanfang: von der Wurzellinie bis zum Nahtübergang am Grundblech, entlang des Grundblechs.</translation>
    </message>
    <message>
        <source>Leg height at the end</source>
        <translation>Schenkelhöhe am Ende</translation>
    </message>
    <message>
        <source>Leg height at the end of the weld, varying linearly from the start; 0 = same as at the start.</source>
        <translation>Schenkelhöhe am Nahtende, linear vom Anfang her veränderlich; 0 = wie am Anfang.</translation>
    </message>
    <message>
        <source>Leg width at the end</source>
        <translation>Schenkelbreite am Ende</translation>
    </message>
    <message>
        <source>Leg width at the end of the weld, varying linearly from the start; 0 = same as at the start.</source>
        <translation>Schenkelbreite am Nahtende, linear vom Anfang her veränderlich; 0 = wie am Anfang.</translation>
    </message>
    <message>
        <source>Convexity</source>
        <translation>Überwölbung</translation>
    </message>
    <message>
        <source>How far the bead&apos;s circular arc through the two toes bulges out beyond their straight line at its middle; negative = concave.</source>
        <translation>Wie weit der Kreisbogen der Raupe durch die beiden Nahtübergänge in der Mitte über deren Verbindungsgerade hinausragt; negativ = konkav.</translation>
    </message>
    <message>
        <source>Clamps</source>
        <translation>Spannpratzen</translation>
    </message>
    <message>
        <source>Clamp pads (20 mm along the weld, 25 mm across, 15 mm high) pressing the base plate&apos;s edge on the weld side, spread evenly along the weld.</source>
        <translation>Spannpratzen (20 mm entlang der Naht, 25 mm quer, 15 mm hoch), die den Rand der Grundplatte auf der Nahtseite niederhalten, gleichmäßig entlang der Naht verteilt.</translation>
    </message>
    <message>
        <source>Spatter</source>
        <translation>Schweißspritzer</translation>
    </message>
    <message>
        <source>Weld spatter: this many half-buried balls (0.2-0.8 mm radius) on the base plate and the rib beside the bead, at least 2 mm beyond its toes.</source>
        <translation>Schweißspritzer: so viele halb eingesunkene Kugeln (Radius 0,2-0,8 mm) auf Grundplatte und Steg neben der Naht, mindestens 2 mm jenseits ihrer Nahtübergänge.</translation>
    </message>
    <message>
        <source>Beads on both sides</source>
        <translation>Nähte auf beiden Seiten</translation>
    </message>
    <message>
        <source>Weld the far side of the rib too (with the same legs).</source>
        <translation>Auch die abgewandte Seite des Stegs schweißen (mit denselben Schenkeln).</translation>
    </message>
    <message>
        <source>Opening angle</source>
        <translation>Öffnungswinkel</translation>
    </message>
    <message>
        <source>Included angle between the two bevels.</source>
        <translation>Eingeschlossener Winkel zwischen den beiden Fugenflanken.</translation>
    </message>
    <message>
        <source>Groove depth</source>
        <translation>Fugentiefe</translation>
    </message>
    <message>
        <source>Depth of the bevels, from the plate top to the root faces.</source>
        <translation>Tiefe der Fugenflanken, von der Blechoberseite bis zu den Stegflanken.</translation>
    </message>
    <message>
        <source>Root face</source>
        <translation>Stegflanke</translation>
    </message>
    <message>
        <source>Height of the vertical root faces below the bevels (plate thickness = depth + root face).</source>
        <translation>Höhe der senkrechten Stegflanken unter den Fugenflanken (Blechdicke = Tiefe + Stegflanke).</translation>
    </message>
    <message>
        <source>Root gap</source>
        <translation>Spaltbreite</translation>
    </message>
    <message>
        <source>Gap between the two root faces.</source>
        <translation>Spalt zwischen den beiden Stegflanken.</translation>
    </message>
    <message>
        <source>Plate width</source>
        <translation>Blechbreite</translation>
    </message>
    <message>
        <source>Width of each plate, from its root face outwards.</source>
        <translation>Breite jedes Blechs, von seiner Stegflanke nach außen.</translation>
    </message>
    <message>
        <source>Length of the plates along the groove.</source>
        <translation>Länge der Bleche entlang der Fuge.</translation>
    </message>
    <message>
        <source>T-joint inspection</source>
        <translation>T-Stoß-Prüfung</translation>
    </message>
    <message>
        <source>Finds the base and the rib plate in a raw scan, the root line where they meet, and measures the fillet weld in slices along its whole length.</source>
        <translation>Findet im Rohscan das Grundblech und das Stegblech sowie die Wurzellinie, an der sie sich treffen, und misst die Kehlnaht in Schnitten über ihre ganze Länge.</translation>
    </message>
    <message>
        <source>default: plates found in any camera frame, every slice along the weld; paper: seed 002 as published (hand-set pass-through ranges, FPFH weld line), for comparison.</source>
        <translation>default: Bleche in jedem Kamerakoordinatensystem gefunden, jeder Schnitt entlang der Naht; paper: Seed 002 wie veröffentlicht (von Hand gesetzte Durchlassbereiche, FPFH-Nahtlinie), zum Vergleich.</translation>
    </message>
    <message>
        <source>Slice step</source>
        <translation>Schnittabstand</translation>
    </message>
    <message>
        <source>Distance between neighbouring slices along the weld.</source>
        <translation>Abstand benachbarter Schnitte entlang der Naht.</translation>
    </message>
    <message>
        <source>Slice width</source>
        <translation>Schnittbreite</translation>
    </message>
    <message>
        <source>Thickness of the band of points measured in each slice; 0 = the slice step.</source>
        <translation>Dicke des in jedem Schnitt gemessenen Punktbands; 0 = der Schnittabstand.</translation>
    </message>
    <message>
        <source>Toe threshold</source>
        <translation>Nahtübergangsschwelle</translation>
    </message>
    <message>
        <source>The profile leaves a plate where it rises more than this many noise sigmas (of the plate fit) above it.</source>
        <translation>Das Profil verlässt ein Blech, wo es sich um mehr als so viele Rausch-Sigmas (der Blechanpassung) darüber erhebt.</translation>
    </message>
    <message>
        <source>Toe sustain length</source>
        <translation>Haltelänge am Nahtübergang</translation>
    </message>
    <message>
        <source>A departure from the plate counts as the toe only when it lasts this long towards the root (single outliers do not).</source>
        <translation>Eine Abweichung vom Blech zählt nur dann als Nahtübergang, wenn sie so lange in Richtung Wurzel anhält (einzelne Ausreißer nicht).</translation>
    </message>
    <message>
        <source>Plane distance</source>
        <translation>Ebenenabstand</translation>
    </message>
    <message>
        <source>RANSAC inlier distance when finding the plates; 0 = six times the noise measured on the largest plane.</source>
        <translation>RANSAC-Inlier-Abstand beim Finden der Bleche; 0 = das Sechsfache des auf der größten Ebene gemessenen Rauschens.</translation>
    </message>
    <message>
        <source>Base plate</source>
        <translation>Grundblech</translation>
    </message>
    <message>
        <source>Which plate is the base: auto (the plate with a surface behind it, such as the table, or reaching beyond the rib), or the plate whose normal is nearest this scan axis.</source>
        <translation>Welches Blech das Grundblech ist: auto (das Blech mit einer Fläche dahinter, etwa dem Tisch, oder das über den Steg hinausreicht) oder das Blech, dessen Normale dieser Scan-Achse am nächsten liegt.</translation>
    </message>
    <message>
        <source>Planes sought</source>
        <translation>Gesuchte Ebenen</translation>
    </message>
    <message>
        <source>How many dominant planes (plates, table, plate edges) are extracted before the joint is chosen among them.</source>
        <translation>Wie viele dominante Ebenen (Bleche, Tisch, Blechkanten) extrahiert werden, bevor unter ihnen der Stoß gewählt wird.</translation>
    </message>
    <message>
        <source>Detection sample</source>
        <translation>Erkennungsstichprobe</translation>
    </message>
    <message>
        <source>Points of the scan used to find the plates; the measurement itself uses every point.</source>
        <translation>Punkte des Scans, mit denen die Bleche gefunden werden; die Messung selbst verwendet jeden Punkt.</translation>
    </message>
    <message>
        <source>Seed of the RANSAC sampling; the same seed gives the same result.</source>
        <translation>Startwert der RANSAC-Zufallsauswahl; derselbe Startwert ergibt dasselbe Ergebnis.</translation>
    </message>
    <message>
        <source>T-joint inspection, seed 002</source>
        <translation type="vanished">T-Stoß-Prüfung, Seed 002</translation>
    </message>
    <message>
        <source>Seed 002&apos;s pipeline with its published values: pass-through, 1 mm voxel grid, region growing, FPFH weld line, RANSAC planes, thin slices with farthest-point endpoints.</source>
        <translation>Die Pipeline von Seed 002 mit ihren veröffentlichten Werten: Durchlassfilter, 1-mm-Voxelgitter, Regionenwachstum, FPFH-Nahtlinie, RANSAC-Ebenen, dünne Schnitte mit Endpunkten nach größtem Abstand.</translation>
    </message>
    <message>
        <source>Pass-through x min</source>
        <translation>Durchlassfilter x min</translation>
    </message>
    <message>
        <source>Lower x limit of the paper&apos;s pass-through (Sect. 3.1).</source>
        <translation>Untere x-Grenze des Durchlassfilters der Veröffentlichung (Abschn. 3.1).</translation>
    </message>
    <message>
        <source>Pass-through x max</source>
        <translation>Durchlassfilter x max</translation>
    </message>
    <message>
        <source>Upper x limit of the pass-through.</source>
        <translation>Obere x-Grenze des Durchlassfilters.</translation>
    </message>
    <message>
        <source>Pass-through y min</source>
        <translation>Durchlassfilter y min</translation>
    </message>
    <message>
        <source>Lower y limit of the pass-through.</source>
        <translation>Untere y-Grenze des Durchlassfilters.</translation>
    </message>
    <message>
        <source>Pass-through y max</source>
        <translation>Durchlassfilter y max</translation>
    </message>
    <message>
        <source>Upper y limit of the pass-through.</source>
        <translation>Obere y-Grenze des Durchlassfilters.</translation>
    </message>
    <message>
        <source>Pass-through z min</source>
        <translation>Durchlassfilter z min</translation>
    </message>
    <message>
        <source>Lower z limit of the pass-through.</source>
        <translation>Untere z-Grenze des Durchlassfilters.</translation>
    </message>
    <message>
        <source>Pass-through z max</source>
        <translation>Durchlassfilter z max</translation>
    </message>
    <message>
        <source>Upper z limit of the pass-through.</source>
        <translation>Obere z-Grenze des Durchlassfilters.</translation>
    </message>
    <message>
        <source>Voxel grid edge before region growing.</source>
        <translation>Voxelkante vor dem Regionenwachstum.</translation>
    </message>
    <message>
        <source>Region growing neighbours</source>
        <translation>Regionenwachstum: Nachbarn</translation>
    </message>
    <message>
        <source>N_neighbor of the region growing.</source>
        <translation>N_neighbor des Regionenwachstums.</translation>
    </message>
    <message>
        <source>Region growing smoothness</source>
        <translation>Regionenwachstum: Glattheit</translation>
    </message>
    <message>
        <source>H_smooth of the region growing.</source>
        <translation>H_smooth des Regionenwachstums.</translation>
    </message>
    <message>
        <source>Region growing curvature</source>
        <translation>Regionenwachstum: Krümmung</translation>
    </message>
    <message>
        <source>Z_curvature of the region growing.</source>
        <translation>Z_curvature des Regionenwachstums.</translation>
    </message>
    <message>
        <source>Region growing minimum size</source>
        <translation>Regionenwachstum: Mindestgröße</translation>
    </message>
    <message>
        <source>S_number: smallest region kept.</source>
        <translation>S_number: kleinste behaltene Region.</translation>
    </message>
    <message>
        <source>FPFH normal neighbours</source>
        <translation>FPFH-Normalennachbarn</translation>
    </message>
    <message>
        <source>N1: neighbours of the normals the FPFH uses.</source>
        <translation>N1: Nachbarn der Normalen, die FPFH verwendet.</translation>
    </message>
    <message>
        <source>FPFH radius factor</source>
        <translation>FPFH-Radiusfaktor</translation>
    </message>
    <message>
        <source>FPFH search radius r = factor x d1 (Eq. 3).</source>
        <translation>FPFH-Suchradius r = Faktor x d1 (Gl. 3).</translation>
    </message>
    <message>
        <source>FPFH bin</source>
        <translation>FPFH-Bin</translation>
    </message>
    <message>
        <source>The FPFH bin that separates weld-line points.</source>
        <translation>Das FPFH-Bin, das die Punkte der Nahtlinie abtrennt.</translation>
    </message>
    <message>
        <source>FPFH threshold</source>
        <translation>FPFH-Schwelle</translation>
    </message>
    <message>
        <source>beta: a point whose bin value is below it is on the weld line.</source>
        <translation>beta: Ein Punkt, dessen Bin-Wert darunter liegt, liegt auf der Nahtlinie.</translation>
    </message>
    <message>
        <source>RANSAC distance</source>
        <translation>RANSAC-Abstand</translation>
    </message>
    <message>
        <source>T_dis of the plates&apos; RANSAC planes.</source>
        <translation>T_dis der RANSAC-Ebenen der Bleche.</translation>
    </message>
    <message>
        <source>RANSAC iterations</source>
        <translation>RANSAC-Iterationen</translation>
    </message>
    <message>
        <source>m_iter of the plates&apos; RANSAC planes.</source>
        <translation>m_iter der RANSAC-Ebenen der Bleche.</translation>
    </message>
    <message>
        <source>Slice thickness factor</source>
        <translation>Schnittdickenfaktor</translation>
    </message>
    <message>
        <source>Slice thickness delta = factor x d1 (Eq. 5).</source>
        <translation>Schnittdicke delta = Faktor x d1 (Gl. 5).</translation>
    </message>
    <message>
        <source>Slice positions</source>
        <translation>Schnittpositionen</translation>
    </message>
    <message>
        <source>Distance between the positions along the weld where the paper&apos;s thin slices are taken (it measures at several locations and averages).</source>
        <translation>Abstand zwischen den Positionen entlang der Naht, an denen die dünnen Schnitte der Veröffentlichung genommen werden (sie misst an mehreren Stellen und mittelt).</translation>
    </message>
    <message>
        <source>Weld grading</source>
        <translation>Nahtbewertung</translation>
    </message>
    <message>
        <source>Grades the measured weld against ISO 5817 and AWS D1.1 limit tables.</source>
        <translation>Bewertet die gemessene Naht anhand der Grenzwerttabellen von ISO 5817 und AWS D1.1.</translation>
    </message>
    <message>
        <source>Quality level</source>
        <translation>Bewertungsgruppe</translation>
    </message>
    <message>
        <source>The ISO 5817 quality level on the drawing; the verdict is given at it.</source>
        <translation>Die ISO-5817-Bewertungsgruppe aus der Zeichnung; in ihr wird das Ergebnis angegeben.</translation>
    </message>
    <message>
        <source>Nominal throat</source>
        <translation>Soll-Nahtdicke</translation>
    </message>
    <message>
        <source>Throat thickness a on the drawing, for ISO 5817&apos;s throat checks; 0 = not given (those checks are skipped).</source>
        <translation>Nahtdicke a aus der Zeichnung, für die Nahtdickenprüfungen von ISO 5817; 0 = nicht angegeben (diese Prüfungen entfallen).</translation>
    </message>
    <message>
        <source>Nominal leg</source>
        <translation>Soll-Schenkellänge</translation>
    </message>
    <message>
        <source>Fillet weld size (leg) on the drawing, for AWS D1.1&apos;s undersize check; 0 = not given.</source>
        <translation>Kehlnahtgröße (Schenkellänge) aus der Zeichnung, für die Unterschreitungsprüfung von AWS D1.1; 0 = nicht angegeben.</translation>
    </message>
    <message>
        <source>Fillet seam path</source>
        <translation>Kehlnahtbahn</translation>
    </message>
    <message>
        <source>A torch path along the root line of a T-joint.</source>
        <translation>Eine Brennerbahn entlang der Wurzellinie eines T-Stoßes.</translation>
    </message>
    <message>
        <source>Stand-off</source>
        <translation>Brennerabstand</translation>
    </message>
    <message>
        <source>Distance of the tool centre point from the root, up the torch axis.</source>
        <translation>Abstand des Werkzeugmittelpunkts (TCP) von der Wurzel, entlang der Brennerachse nach oben.</translation>
    </message>
    <message>
        <source>Work angle</source>
        <translation>Anstellwinkel</translation>
    </message>
    <message>
        <source>Angle of the torch from the base plate towards the rib; 0 = on the bisector of the joint.</source>
        <translation>Winkel des Brenners vom Grundblech zum Steg hin; 0 = auf der Winkelhalbierenden des Stoßes.</translation>
    </message>
    <message>
        <source>Travel angle</source>
        <translation>Neigungswinkel</translation>
    </message>
    <message>
        <source>Tilt of the torch along the travel: positive pushes (the wire points ahead), negative drags.</source>
        <translation>Neigung des Brenners in Schweißrichtung: positiv stechend (der Draht zeigt nach vorn), negativ schleppend.</translation>
    </message>
    <message>
        <source>Reverse travel</source>
        <translation>Umgekehrte Schweißrichtung</translation>
    </message>
    <message>
        <source>Weld from the end of the root line back to its start.</source>
        <translation>Vom Ende der Wurzellinie zurück zu ihrem Anfang schweißen.</translation>
    </message>
    <message>
        <source>Pose spacing</source>
        <translation>Posenabstand</translation>
    </message>
    <message>
        <source>Distance between the poses along the weld; 0 = start and end only.</source>
        <translation>Abstand der Posen entlang der Naht; 0 = nur Anfang und Ende.</translation>
    </message>
    <message>
        <source>The approach point lies this far up the torch axis from the start.</source>
        <translation>Der Anfahrpunkt liegt so weit entlang der Brennerachse über dem Anfang.</translation>
    </message>
    <message>
        <source>Retreat distance</source>
        <translation>Abfahrabstand</translation>
    </message>
    <message>
        <source>The retreat point lies this far up the torch axis from the end.</source>
        <translation>Der Abfahrpunkt liegt so weit entlang der Brennerachse über dem Ende.</translation>
    </message>
    <message>
        <source>Welding speed</source>
        <translation>Schweißgeschwindigkeit</translation>
    </message>
    <message>
        <source>Travel speed while welding.</source>
        <translation>Verfahrgeschwindigkeit beim Schweißen.</translation>
    </message>
    <message>
        <source>Steel mesh planner</source>
        <translation>Stahlmattenplaner</translation>
    </message>
    <message>
        <source>Finds the bars of a steel mesh, every crossing, its gap and process, and the welding points P, E1, F1, G1, H1 (seed 000).</source>
        <translation>Findet die Stäbe einer Stahlmatte, jede Kreuzung, ihren Spalt und ihr Verfahren sowie die Schweißpunkte P, E1, F1, G1, H1 (Seed 000).</translation>
    </message>
    <message>
        <source>default: bars fitted as cylinders, gap = axis distance - both radii; paper: seed 000&apos;s chain (RANSAC lines, SVD lines, gap = D_MN - d_up), for comparison.</source>
        <translation>default: Stäbe als Zylinder angepasst, Spalt = Achsabstand - beide Radien; paper: die Kette von Seed 000 (RANSAC-Linien, SVD-Linien, Spalt = D_MN - d_up), zum Vergleich.</translation>
    </message>
    <message>
        <source>Measured diameter of the upper bars; 0 = fit it from the scan (the paper&apos;s method needs it).</source>
        <translation>Gemessener Durchmesser der oberen Stäbe; 0 = aus dem Scan anpassen (die Methode der Veröffentlichung braucht ihn).</translation>
    </message>
    <message>
        <source>Measured diameter of the lower bars; 0 = fit it from the scan (the paper&apos;s method needs it).</source>
        <translation>Gemessener Durchmesser der unteren Stäbe; 0 = aus dem Scan anpassen (die Methode der Veröffentlichung braucht ihn).</translation>
    </message>
    <message>
        <source>Spot welding gap limit</source>
        <translation>Spaltgrenze Punktschweißen</translation>
    </message>
    <message>
        <source>Crossings with a gap under this are spot welded, the others arc welded (seed 000: 2 mm).</source>
        <translation>Kreuzungen mit kleinerem Spalt werden punktgeschweißt, die übrigen lichtbogengeschweißt (Seed 000: 2 mm).</translation>
    </message>
    <message>
        <source>Large gap</source>
        <translation>Großer Spalt</translation>
    </message>
    <message>
        <source>Arc welds with a gap over this get large_gap_passes passes.</source>
        <translation>Lichtbogennähte mit größerem Spalt erhalten large_gap_passes Lagen.</translation>
    </message>
    <message>
        <source>Arc passes</source>
        <translation>Lichtbogenlagen</translation>
    </message>
    <message>
        <source>Passes of an arc weld (H1 -&gt; E1 -&gt; G1, then back) when the gap is not large.</source>
        <translation>Lagen einer Lichtbogennaht (H1 -&gt; E1 -&gt; G1, dann zurück), wenn der Spalt nicht groß ist.</translation>
    </message>
    <message>
        <source>Large-gap passes</source>
        <translation>Lagen bei großem Spalt</translation>
    </message>
    <message>
        <source>Passes of an arc weld whose gap is over large_gap_mm.</source>
        <translation>Lagen einer Lichtbogennaht, deren Spalt größer als large_gap_mm ist.</translation>
    </message>
    <message>
        <source>Torch tilt</source>
        <translation>Brennerneigung</translation>
    </message>
    <message>
        <source>Tilt of the torch from straight down, away from the upper bar (towards E1&apos;s side).</source>
        <translation>Neigung des Brenners aus der Senkrechten, weg vom oberen Stab (zur Seite von E1 hin).</translation>
    </message>
    <message>
        <source>Arc welding speed</source>
        <translation>Lichtbogen-Schweißgeschwindigkeit</translation>
    </message>
    <message>
        <source>Travel speed of the arc welds in the plan.</source>
        <translation>Verfahrgeschwindigkeit der Lichtbogennähte im Plan.</translation>
    </message>
    <message>
        <source>Background distance</source>
        <translation>Hintergrundabstand</translation>
    </message>
    <message>
        <source>Points this close to the dominant background plane (the table) are removed.</source>
        <translation>Punkte so nah an der dominanten Hintergrundebene (dem Tisch) werden entfernt.</translation>
    </message>
    <message>
        <source>Maximum height</source>
        <translation>Maximale Höhe</translation>
    </message>
    <message>
        <source>Points farther than this above the background plane are ignored.</source>
        <translation>Punkte, die weiter als dies über der Hintergrundebene liegen, werden ignoriert.</translation>
    </message>
    <message>
        <source>Cylinder fit tolerance</source>
        <translation>Toleranz der Zylinderanpassung</translation>
    </message>
    <message>
        <source>Points within this distance of a bar&apos;s cylinder belong to the bar (a few times the scan noise).</source>
        <translation>Punkte innerhalb dieses Abstands vom Zylinder eines Stabs gehören zum Stab (einige Male das Scanrauschen).</translation>
    </message>
    <message>
        <source>Minimum points per bar</source>
        <translation>Mindestpunkte pro Stab</translation>
    </message>
    <message>
        <source>A bar needs at least this many points.</source>
        <translation>Ein Stab braucht mindestens so viele Punkte.</translation>
    </message>
    <message>
        <source>Minimum bar length</source>
        <translation>Mindeststablänge</translation>
    </message>
    <message>
        <source>A bar&apos;s points must span at least this length (and three diameters).</source>
        <translation>Die Punkte eines Stabs müssen mindestens diese Länge (und drei Durchmesser) überspannen.</translation>
    </message>
    <message>
        <source>Minimum crossing angle</source>
        <translation>Minimaler Kreuzungswinkel</translation>
    </message>
    <message>
        <source>Bars closer than this to parallel belong to the same layer direction.</source>
        <translation>Stäbe, die paralleler als dies sind, gehören zur selben Lagenrichtung.</translation>
    </message>
    <message>
        <source>Seed of the random samples (the same seed gives the same result).</source>
        <translation>Startwert der Zufallsstichproben (derselbe Startwert ergibt dasselbe Ergebnis).</translation>
    </message>
    <message>
        <source>Paper: pass-through field</source>
        <translation type="vanished">Paper: Durchlassfeld</translation>
    </message>
    <message>
        <source>paper method: the field its pass-through cuts (seed 000: x).</source>
        <translation>Methode der Veröffentlichung: das Feld, das ihr Durchlassfilter schneidet (Seed 000: x).</translation>
    </message>
    <message>
        <source>Paper: pass-through minimum</source>
        <translation type="vanished">Paper: Durchlass-Minimum</translation>
    </message>
    <message>
        <source>paper method: pass-through lower limit (seed 000: -10).</source>
        <translation>Methode der Veröffentlichung: untere Grenze des Durchlassfilters (Seed 000: -10).</translation>
    </message>
    <message>
        <source>Paper: pass-through maximum</source>
        <translation type="vanished">Paper: Durchlass-Maximum</translation>
    </message>
    <message>
        <source>paper method: pass-through upper limit (seed 000: 140).</source>
        <translation>Methode der Veröffentlichung: obere Grenze des Durchlassfilters (Seed 000: 140).</translation>
    </message>
    <message>
        <source>Paper: plane threshold</source>
        <translation type="vanished">Paper: Ebenenschwelle</translation>
    </message>
    <message>
        <source>paper method: RANSAC plane threshold, the outliers are kept (seed 000: 6).</source>
        <translation>Methode der Veröffentlichung: RANSAC-Ebenenschwelle, die Ausreißer werden behalten (Seed 000: 6).</translation>
    </message>
    <message>
        <source>Paper: plane iterations</source>
        <translation type="vanished">Paper: Ebeneniterationen</translation>
    </message>
    <message>
        <source>paper method: RANSAC plane iterations.</source>
        <translation>Methode der Veröffentlichung: RANSAC-Ebeneniterationen.</translation>
    </message>
    <message>
        <source>Paper: line threshold</source>
        <translation type="vanished">Paper: Linienschwelle</translation>
    </message>
    <message>
        <source>paper method: RANSAC line clustering threshold (seed 000: 10).</source>
        <translation>Methode der Veröffentlichung: Schwelle der RANSAC-Linienclusterung (Seed 000: 10).</translation>
    </message>
    <message>
        <source>Paper: line iterations</source>
        <translation type="vanished">Paper: Linieniterationen</translation>
    </message>
    <message>
        <source>paper method: RANSAC line iterations per bar.</source>
        <translation>Methode der Veröffentlichung: RANSAC-Linieniterationen pro Stab.</translation>
    </message>
    <message>
        <source>Paper: outlier radius</source>
        <translation type="vanished">Paper: Ausreißerradius</translation>
    </message>
    <message>
        <source>paper method: radius outlier removal radius per bar (seed 000: 2.5).</source>
        <translation>Methode der Veröffentlichung: Radius des Radius-Ausreißerfilters pro Stab (Seed 000: 2,5).</translation>
    </message>
    <message>
        <source>Paper: outlier neighbours</source>
        <translation type="vanished">Paper: Ausreißernachbarn</translation>
    </message>
    <message>
        <source>paper method: radius outlier removal minimum neighbours (seed 000: 12).</source>
        <translation>Methode der Veröffentlichung: Mindestanzahl Nachbarn des Radius-Ausreißerfilters (Seed 000: 12).</translation>
    </message>
    <message>
        <source>B-spline fit</source>
        <translation>B-Spline-Anpassung</translation>
    </message>
    <message>
        <source>Least-squares B-spline through noisy seam points (seed 001, seed 004).</source>
        <translation>B-Spline nach kleinsten Quadraten durch verrauschte Nahtpunkte (Seed 001, Seed 004).</translation>
    </message>
    <message>
        <source>Control points</source>
        <translation>Kontrollpunkte</translation>
    </message>
    <message>
        <source>Number of control points (seed 001: 10).</source>
        <translation>Anzahl der Kontrollpunkte (Seed 001: 10).</translation>
    </message>
    <message>
        <source>Degree</source>
        <translation>Grad</translation>
    </message>
    <message>
        <source>Polynomial degree of the spans (3 = cubic).</source>
        <translation>Polynomgrad der Segmente (3 = kubisch).</translation>
    </message>
    <message>
        <source>Closed</source>
        <translation>Geschlossen</translation>
    </message>
    <message>
        <source>A closed loop (a pipe saddle) instead of an open seam.</source>
        <translation>Eine geschlossene Schleife (ein Rohrsattel) statt einer offenen Naht.</translation>
    </message>
    <message>
        <source>Parameter corrections</source>
        <translation>Parameterkorrekturen</translation>
    </message>
    <message>
        <source>Times the points&apos; curve parameters are moved to their nearest curve points and the control points solved again.</source>
        <translation>Wie oft die Kurvenparameter der Punkte auf ihre nächsten Kurvenpunkte verschoben und die Kontrollpunkte neu gelöst werden.</translation>
    </message>
    <message>
        <source>Cone-block user frame</source>
        <translation>Benutzerkoordinatensystem aus Kegelblöcken</translation>
    </message>
    <message>
        <source>Finds the cone calibration blocks, fits each cone&apos;s apex and builds the three-point user frame; with taught points, the camera&apos;s pose in the robot base.</source>
        <translation>Findet die Kegel-Kalibrierblöcke, passt die Spitze jedes Kegels an und bildet das Dreipunkt-Benutzerkoordinatensystem; mit eingelernten Punkten auch die Pose der Kamera in der Roboterbasis.</translation>
    </message>
    <message>
        <source>Number of blocks expected in the scan; 0 = as many as are found (at least 3).</source>
        <translation>Anzahl der im Scan erwarteten Blöcke; 0 = so viele, wie gefunden werden (mindestens 3).</translation>
    </message>
    <message>
        <source>Block diameter</source>
        <translation>Blockdurchmesser</translation>
    </message>
    <message>
        <source>Diameter of the blocks; 0 = measured from the round clusters.</source>
        <translation>Durchmesser der Blöcke; 0 = aus den runden Clustern gemessen.</translation>
    </message>
    <message>
        <source>Table band</source>
        <translation>Tischband</translation>
    </message>
    <message>
        <source>Points this close to the table plane are removed with it.</source>
        <translation>Punkte so nah an der Tischebene werden mit ihr entfernt.</translation>
    </message>
    <message>
        <source>Cluster gap</source>
        <translation>Clusterabstand</translation>
    </message>
    <message>
        <source>Minimum points</source>
        <translation>Mindestpunkte</translation>
    </message>
    <message>
        <source>Clusters with fewer points are not blocks.</source>
        <translation>Cluster mit weniger Punkten sind keine Blöcke.</translation>
    </message>
    <message>
        <source>Fixed half-angle</source>
        <translation>Fester Halbwinkel</translation>
    </message>
    <message>
        <source>The cones&apos; machined half-angle, held fixed in the fit; 0 = fitted.</source>
        <translation>Der gefertigte Halbwinkel der Kegel, in der Anpassung festgehalten; 0 = angepasst.</translation>
    </message>
    <message>
        <source>Sensor noise</source>
        <translation>Sensorrauschen</translation>
    </message>
    <message>
        <source>The scanner&apos;s noise (1 sigma) that scales the robust loss; 0 = estimated from each cone&apos;s residuals.</source>
        <translation>Das Rauschen des Scanners (1 Sigma), das die robuste Verlustfunktion skaliert; 0 = aus den Residuen jedes Kegels geschätzt.</translation>
    </message>
    <message>
        <source>Robust loss scale</source>
        <translation>Skala der robusten Verlustfunktion</translation>
    </message>
    <message>
        <source>Residuals beyond this many noise sigmas count linearly (Huber loss).</source>
        <translation>Residuen jenseits so vieler Rausch-Sigmas zählen linear (Huber-Verlust).</translation>
    </message>
    <message>
        <source>Tip trim</source>
        <translation>Spitzenbeschnitt</translation>
    </message>
    <message>
        <source>Points closer than this to the apex (along the surface) are not fitted.</source>
        <translation>Punkte, die näher als dies an der Spitze liegen (entlang der Fläche), werden nicht angepasst.</translation>
    </message>
    <message>
        <source>Rim trim</source>
        <translation>Randbeschnitt</translation>
    </message>
    <message>
        <source>Points closer than this to the cone&apos;s rim (along the surface) are not fitted.</source>
        <translation>Punkte, die näher als dies am Rand des Kegels liegen (entlang der Fläche), werden nicht angepasst.</translation>
    </message>
    <message>
        <source>RANSAC band</source>
        <translation>RANSAC-Band</translation>
    </message>
    <message>
        <source>Inlier band of the RANSAC start.</source>
        <translation>Inlier-Band des RANSAC-Starts.</translation>
    </message>
    <message>
        <source>Upper limit on the cone hypotheses per block (fewer when the cone is clear).</source>
        <translation>Obergrenze der Kegelhypothesen pro Block (weniger, wenn der Kegel eindeutig ist).</translation>
    </message>
    <message>
        <source>Z rule</source>
        <translation>Z-Regel</translation>
    </message>
    <message>
        <source>vendor: Z = (PB-PA) x (PC-PA) as KUKA, Fanuc and Yaskawa teach a user frame; paper: Z = (PC-PA) x (PB-PA) as seed 003 writes it (Z and Y flipped).</source>
        <translation>vendor: Z = (PB-PA) x (PC-PA), wie KUKA, Fanuc und Yaskawa ein Benutzerkoordinatensystem einlernen; paper: Z = (PC-PA) x (PB-PA), wie Seed 003 es schreibt (Z und Y gespiegelt).</translation>
    </message>
    <message>
        <source>Camera fit</source>
        <translation>Kameraanpassung</translation>
    </message>
    <message>
        <source>least_squares: rigid fit over the taught points; three_point: the paper&apos;s composition of the two three-point frames (PA, PB, PC only).</source>
        <translation>least_squares: starre Anpassung über die eingelernten Punkte; three_point: die Verknüpfung der beiden Dreipunkt-Koordinatensysteme aus der Veröffentlichung (nur PA, PB, PC).</translation>
    </message>
    <message>
        <source>Fitted taught points</source>
        <translation>Angepasste eingelernte Punkte</translation>
    </message>
    <message>
        <source>Taught points used in the camera fit: 0 = all; n = the first n (at least 3), the others are checkpoints.</source>
        <translation>In der Kameraanpassung verwendete eingelernte Punkte: 0 = alle; n = die ersten n (mindestens 3), die übrigen sind Kontrollpunkte.</translation>
    </message>
    <message>
        <source>Match tolerance</source>
        <translation>Zuordnungstoleranz</translation>
    </message>
    <message>
        <source>Largest RMS side-length difference of the taught and the fitted triangle, and largest distance of a further taught point from its apex.</source>
        <translation>Größte RMS-Differenz der Seitenlängen des eingelernten und des angepassten Dreiecks und größter Abstand eines weiteren eingelernten Punkts von seiner Spitze.</translation>
    </message>
    <message>
        <source>Scan to paper frame</source>
        <translation type="vanished">Scan ins Koordinatensystem der Veröffentlichung</translation>
    </message>
    <message>
        <source>Rigid transform (4x4, row-major) from the scan into the paper&apos;s frame (weld along x, base towards +y, z up) applied before the pass-through; results are given back in the scan frame.</source>
        <translation>Starre Transformation (4x4, zeilenweise) vom Scan in das Koordinatensystem der Veröffentlichung (Naht entlang x, Grundblech Richtung +y, z nach oben), vor dem Durchlassfilter angewandt; Ergebnisse werden im Scan-Koordinatensystem zurückgegeben.</translation>
    </message>
    <message>
        <source>Imperfection tolerance</source>
        <translation>Unregelmäßigkeitstoleranz</translation>
    </message>
    <message>
        <source>Deviations up to this size (the measurement&apos;s uncertainty) are not imperfections: a throat this much under the nominal is not too small and adds no short-imperfection length.</source>
        <translation>Abweichungen bis zu dieser Größe (der Messunsicherheit) sind keine Unregelmäßigkeiten: Eine Nahtdicke so viel unter dem Sollwert ist nicht zu klein und trägt keine Länge kurzer Unregelmäßigkeiten bei.</translation>
    </message>
    <message>
        <source>Largest bar diameter</source>
        <translation>Größter Stabdurchmesser</translation>
    </message>
    <message>
        <source>No bar is thicker than this (it separates bars from broader things).</source>
        <translation>Kein Stab ist dicker als dies (trennt Stäbe von breiteren Objekten).</translation>
    </message>
    <message>
        <source>RANSAC line</source>
        <translation>RANSAC-Linie</translation>
    </message>
    <message>
        <source>Finds straight lines (a bar seen as a line, an edge) and keeps their points or the other points.</source>
        <translation>Findet Geraden (einen als Linie gesehenen Stab, eine Kante) und behält ihre Punkte oder die übrigen Punkte.</translation>
    </message>
    <message>
        <source>RANSAC circle</source>
        <translation>RANSAC-Kreis</translation>
    </message>
    <message>
        <source>Finds circles in 3D (a hole&apos;s rim, a pipe&apos;s cut edge) and keeps their points or the other points.</source>
        <translation>Findet Kreise in 3D (den Rand einer Bohrung, die Schnittkante eines Rohrs) und behält ihre Punkte oder die übrigen Punkte.</translation>
    </message>
    <message>
        <source>RANSAC sphere</source>
        <translation>RANSAC-Kugel</translation>
    </message>
    <message>
        <source>Finds spheres (calibration balls) and keeps their points or the other points.</source>
        <translation>Findet Kugeln (Kalibrierkugeln) und behält ihre Punkte oder die übrigen Punkte.</translation>
    </message>
    <message>
        <source>RANSAC cylinder</source>
        <translation>RANSAC-Zylinder</translation>
    </message>
    <message>
        <source>Finds cylinders (round bars, pipes) from points and their normals and keeps their points or the other points.</source>
        <translation>Findet Zylinder (Rundstäbe, Rohre) aus Punkten und ihren Normalen und behält ihre Punkte oder die übrigen Punkte.</translation>
    </message>
    <message>
        <source>Points this close to the model are its inliers.</source>
        <translation>Punkte, die so nah am Modell liegen, sind seine Inlier.</translation>
    </message>
    <message>
        <source>Upper limit on the hypotheses drawn per model (fewer when the model is clear).</source>
        <translation>Obergrenze der gezogenen Hypothesen pro Modell (weniger, wenn das Modell eindeutig ist).</translation>
    </message>
    <message>
        <source>inliers: keep the models&apos; points; outliers: remove the models.</source>
        <translation>inliers: die Punkte der Modelle behalten; outliers: die Modelle entfernen.</translation>
    </message>
    <message>
        <source>Models</source>
        <translation>Modelle</translation>
    </message>
    <message>
        <source>How many models to extract one after another, each from the points the earlier ones left; each gets its own id.</source>
        <translation>Wie viele Modelle nacheinander extrahiert werden, jedes aus den Punkten, die die vorigen übrig ließen; jedes erhält eine eigene Id.</translation>
    </message>
    <message>
        <source>Minimum inliers</source>
        <translation>Mindestanzahl Inlier</translation>
    </message>
    <message>
        <source>A second or later model with fewer inliers ends the search.</source>
        <translation>Ein zweites oder späteres Modell mit weniger Inliern beendet die Suche.</translation>
    </message>
    <message>
        <source>Minimum radius</source>
        <translation>Minimaler Radius</translation>
    </message>
    <message>
        <source>Models with a smaller radius are rejected.</source>
        <translation>Modelle mit kleinerem Radius werden verworfen.</translation>
    </message>
    <message>
        <source>Maximum radius</source>
        <translation>Maximaler Radius</translation>
    </message>
    <message>
        <source>Models with a larger radius are rejected.</source>
        <translation>Modelle mit größerem Radius werden verworfen.</translation>
    </message>
    <message>
        <source>Normal neighbours</source>
        <translation>Normalennachbarn</translation>
    </message>
    <message>
        <source>Neighbours for the normals of the sampled points when the cloud has no normals.</source>
        <translation>Nachbarn für die Normalen der gezogenen Punkte, wenn die Wolke keine Normalen hat.</translation>
    </message>
    <message>
        <source>Seed of the random sampling; the same seed gives the same model.</source>
        <translation>Startwert der Zufallsauswahl; derselbe Startwert ergibt dasselbe Modell.</translation>
    </message>
    <message>
        <source>Points closer than this belong to the same block; 0 = 4.5 x the surfaces&apos; point spacing.</source>
        <translation>Punkte, die näher als dies beieinander liegen, gehören zum selben Block; 0 = 4,5 x der Punktabstand der Flächen.</translation>
    </message>
    <message>
        <source>How many planes to extract one after another, each from the points the earlier ones left; each gets its own id.</source>
        <translation type="vanished">Wie viele Ebenen nacheinander gesucht werden, jede in den Punkten, die die vorigen übrig ließen; jede erhält eine eigene Nummer.</translation>
    </message>
    <message>
        <source>A second or later plane with fewer inliers ends the search.</source>
        <translation type="vanished">Eine zweite oder spätere Ebene mit weniger Inliern beendet die Suche.</translation>
    </message>
    <message>
        <source>RANSAC cone</source>
        <translation>RANSAC-Kegel</translation>
    </message>
    <message>
        <source>Finds cones (calibration blocks&apos; cones, nozzles, countersinks) from points and their normals and keeps their points or the other points.</source>
        <translation>Findet Kegel (Kegel von Kalibrierblöcken, Düsen, Senkungen) aus Punkten und ihren Normalen und behält ihre Punkte oder die übrigen.</translation>
    </message>
    <message>
        <source>Minimum half-angle</source>
        <translation>Minimaler halber Öffnungswinkel</translation>
    </message>
    <message>
        <source>Cones with a smaller half-angle are rejected (near 0 a cone is a cylinder).</source>
        <translation>Kegel mit kleinerem halben Öffnungswinkel werden verworfen (nahe 0 ist ein Kegel ein Zylinder).</translation>
    </message>
    <message>
        <source>Maximum half-angle</source>
        <translation>Maximaler halber Öffnungswinkel</translation>
    </message>
    <message>
        <source>Cones with a larger half-angle are rejected (near 90 a cone is a plane).</source>
        <translation>Kegel mit größerem halben Öffnungswinkel werden verworfen (nahe 90 ist ein Kegel eine Ebene).</translation>
    </message>
    <message>
        <source>Exposure</source>
        <translation>Belichtung</translation>
    </message>
    <message>
        <source>Exposure relative to a normal capture (seed 004&apos;s high grey-expectation capture is about 2-2.5: the plates saturate, the seam stays dark).</source>
        <translation>Belichtung relativ zu einer normalen Aufnahme (die Aufnahme mit hohem Grauwert aus Seed 004 liegt bei etwa 2–2,5: die Bleche sättigen, die Naht bleibt dunkel).</translation>
    </message>
    <message>
        <source>Lamp offset</source>
        <translation>Lampenversatz</translation>
    </message>
    <message>
        <source>Distance of the point lamp from the camera centre, towards the image&apos;s top left.</source>
        <translation>Abstand der Punktlampe vom Kamerazentrum, zur linken oberen Bildecke hin.</translation>
    </message>
    <message>
        <source>Ambient light</source>
        <translation>Umgebungslicht</translation>
    </message>
    <message>
        <source>Share of the light that reaches every surface, shadowed or not.</source>
        <translation>Anteil des Lichts, der jede Fläche erreicht, ob beschattet oder nicht.</translation>
    </message>
    <message>
        <source>Specular strength</source>
        <translation>Glanzstärke</translation>
    </message>
    <message>
        <source>Height of the Blinn-Phong lobe on the metal (pipes, plates, beads).</source>
        <translation>Höhe der Blinn-Phong-Glanzkeule auf dem Metall (Rohre, Bleche, Raupen).</translation>
    </message>
    <message>
        <source>Shininess</source>
        <translation>Glanzschärfe</translation>
    </message>
    <message>
        <source>Blinn-Phong exponent: higher is a smaller, sharper highlight.</source>
        <translation>Blinn-Phong-Exponent: höher ergibt einen kleineren, schärferen Glanzpunkt.</translation>
    </message>
    <message>
        <source>Texture</source>
        <translation>Textur</translation>
    </message>
    <message>
        <source>Amplitude of the albedo&apos;s noise texture (mill scale, stains).</source>
        <translation>Amplitude der Rauschtextur der Albedo (Zunder, Flecken).</translation>
    </message>
    <message>
        <source>Scratches</source>
        <translation>Kratzer</translation>
    </message>
    <message>
        <source>Density and contrast of brushing streaks and scratches on the metal.</source>
        <translation>Dichte und Kontrast von Schleifspuren und Kratzern auf dem Metall.</translation>
    </message>
    <message>
        <source>Seam contrast</source>
        <translation>Nahtkontrast</translation>
    </message>
    <message>
        <source>How much darker the seam band is than the metal beside it (negative: brighter, a polished bead).</source>
        <translation>Wie viel dunkler der Nahtstreifen als das Metall daneben ist (negativ: heller, eine polierte Raupe).</translation>
    </message>
    <message>
        <source>Shadows</source>
        <translation>Schatten</translation>
    </message>
    <message>
        <source>Cast shadows from the lamp.</source>
        <translation>Schlagschatten der Lampe.</translation>
    </message>
    <message>
        <source>Vignetting</source>
        <translation>Vignettierung</translation>
    </message>
    <message>
        <source>Share of the brightness lost at the image corners.</source>
        <translation>Anteil der Helligkeit, der in den Bildecken verloren geht.</translation>
    </message>
    <message>
        <source>Read noise</source>
        <translation>Ausleserauschen</translation>
    </message>
    <message>
        <source>Standard deviation of the Gaussian noise added to every pixel.</source>
        <translation>Standardabweichung des Gaußschen Rauschens, das jedem Pixel hinzugefügt wird.</translation>
    </message>
    <message>
        <source>Shot noise</source>
        <translation>Schrotrauschen</translation>
    </message>
    <message>
        <source>Variance of the photon noise per grey value (variance = this x value).</source>
        <translation>Varianz des Photonenrauschens je Grauwert (Varianz = dieser Wert x Grauwert).</translation>
    </message>
    <message>
        <source>Motion blur</source>
        <translation>Bewegungsunschärfe</translation>
    </message>
    <message>
        <source>Length of the motion blur during the exposure; 0 = none.</source>
        <translation>Länge der Bewegungsunschärfe während der Belichtung; 0 = keine.</translation>
    </message>
    <message>
        <source>Motion blur direction</source>
        <translation>Richtung der Bewegungsunschärfe</translation>
    </message>
    <message>
        <source>Direction of the motion in the image, from +u towards +v.</source>
        <translation>Richtung der Bewegung im Bild, von +u nach +v.</translation>
    </message>
    <message>
        <source>Radial distortion k1</source>
        <translation>Radiale Verzeichnung k1</translation>
    </message>
    <message>
        <source>OpenCV&apos;s k1 of the frame&apos;s lens (written to the YAML); 0 = an ideal pinhole, as the scan&apos;s camera.</source>
        <translation>OpenCVs k1 des Objektivs (in die YAML geschrieben); 0 = ideale Lochkamera wie die Kamera des Scans.</translation>
    </message>
    <message>
        <source>Radial distortion k2</source>
        <translation>Radiale Verzeichnung k2</translation>
    </message>
    <message>
        <source>OpenCV&apos;s k2 of the frame&apos;s lens.</source>
        <translation>OpenCVs k2 des Objektivs.</translation>
    </message>
    <message>
        <source>Stereo baseline</source>
        <translation>Stereobasis</translation>
    </message>
    <message>
        <source>Distance between the two cameras of a stereo pair, placed either side of the scan&apos;s camera along its x axis.</source>
        <translation>Abstand der beiden Kameras eines Stereopaars, zu beiden Seiten der Scan-Kamera entlang ihrer x-Achse.</translation>
    </message>
    <message>
        <source>Stereo toe-in</source>
        <translation>Stereo-Einwärtsdrehung</translation>
    </message>
    <message>
        <source>Angle by which the two cameras of a pair turn towards each other (half each).</source>
        <translation>Winkel, um den sich die beiden Kameras eines Paars zueinander drehen (je die Hälfte).</translation>
    </message>
    <message>
        <source>Rendered frame</source>
        <translation>Gerendertes Bild</translation>
    </message>
    <message>
        <source>A grey image of the simulated part from the scan&apos;s camera, with its organised cloud, pixel labels and the seams in 3-D and in pixels.</source>
        <translation>Ein Graubild des simulierten Bauteils aus der Kamera des Scans, mit organisierter Punktwolke, Pixel-Labels und den Nähten in 3-D und in Pixeln.</translation>
    </message>
    <message>
        <source>Root gap at the end</source>
        <translation>Wurzelspalt am Ende</translation>
    </message>
    <message>
        <source>Root gap at the groove&apos;s far end; it changes linearly from root_gap_mm, so the width and area vary along the groove.</source>
        <translation>Wurzelspalt am fernen Ende der Fuge; er ändert sich linear ab root_gap_mm, sodass Breite und Fläche entlang der Fuge variieren.</translation>
    </message>
    <message>
        <source>Curve amplitude</source>
        <translation>Krümmungsamplitude</translation>
    </message>
    <message>
        <source>Sideways amplitude of the groove&apos;s centre line (one sine period over its length).</source>
        <translation>Seitliche Amplitude der Fugenmittellinie (eine Sinusperiode über ihre Länge).</translation>
    </message>
    <message>
        <source>Seam path</source>
        <translation>Nahtverlauf</translation>
    </message>
    <message>
        <source>straight or s_curve (one sine period over the seam&apos;s length).</source>
        <translation>straight oder s_curve (eine Sinusperiode über die Nahtlänge).</translation>
    </message>
    <message>
        <source>Width of the gap between the two plates&apos; edges.</source>
        <translation>Breite des Spalts zwischen den Kanten der beiden Bleche.</translation>
    </message>
    <message>
        <source>S amplitude</source>
        <translation>S-Amplitude</translation>
    </message>
    <message>
        <source>Sideways amplitude of the S-shaped seam.</source>
        <translation>Seitliche Amplitude der S-förmigen Naht.</translation>
    </message>
    <message>
        <source>Seam length</source>
        <translation>Nahtlänge</translation>
    </message>
    <message>
        <source>Length of the plates along the seam.</source>
        <translation>Länge der Bleche entlang der Naht.</translation>
    </message>
    <message>
        <source>Width of each plate, from the seam outwards.</source>
        <translation>Breite jedes Blechs, von der Naht nach außen.</translation>
    </message>
    <message>
        <source>Plate thickness</source>
        <translation>Blechdicke</translation>
    </message>
    <message>
        <source>Thickness of both plates.</source>
        <translation>Dicke beider Bleche.</translation>
    </message>
    <message>
        <source>Axis angle</source>
        <translation>Achswinkel</translation>
    </message>
    <message>
        <source>Angle between the two pipes&apos; axes (90 = orthogonal; less = oblique).</source>
        <translation>Winkel zwischen den Achsen der beiden Rohre (90 = rechtwinklig; weniger = schräg).</translation>
    </message>
    <message>
        <source>Axis offset</source>
        <translation>Achsversatz</translation>
    </message>
    <message>
        <source>Distance between the two axes along their common perpendicular (0 = they meet); |offset| + branch radius &lt;= main radius.</source>
        <translation>Abstand der beiden Achsen entlang ihres gemeinsamen Lots (0 = sie schneiden sich); |Versatz| + Abzweigradius &lt;= Hauptradius.</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>Art</translation>
    </message>
    <message>
        <source>orthogonal, oblique, offset or oblique_offset, checked against the axis angle and offset; auto = whichever they make.</source>
        <translation>orthogonal, oblique, offset oder oblique_offset, geprüft gegen Achswinkel und Versatz; auto = was sich daraus ergibt.</translation>
    </message>
    <message>
        <source>Seam width</source>
        <translation>Nahtbreite</translation>
    </message>
    <message>
        <source>Width of the seam along the intersection in the image (0.3-0.5 for seed 004&apos;s saddle-shaped narrow butt seam).</source>
        <translation>Breite der Naht entlang der Verschneidung im Bild (0,3–0,5 für die sattelförmige schmale Stumpfnaht aus Seed 004).</translation>
    </message>
    <message>
        <source>Seam from one frame</source>
        <translation>Naht aus einem Bild</translation>
    </message>
    <message>
        <source>Edges, edge chains and lifting to 3-D through the organised cloud (seed 001 §4.1-4.2).</source>
        <translation>Kanten, Kantenketten und Anheben in 3-D über die organisierte Punktwolke (Seed 001 §4.1–4.2).</translation>
    </message>
    <message>
        <source>default: the seam point where two lines fitted to the depth profile meet; paper001: the deepest pixel of the profile.</source>
        <translation>default: der Nahtpunkt, in dem sich zwei an das Tiefenprofil angepasste Geraden schneiden; paper001: das tiefste Pixel des Profils.</translation>
    </message>
    <message>
        <source>Smoothing</source>
        <translation>Glättung</translation>
    </message>
    <message>
        <source>Standard deviation of the Gaussian smoothing (0 = none).</source>
        <translation>Standardabweichung der Gaußglättung (0 = keine).</translation>
    </message>
    <message>
        <source>Lower gradient threshold</source>
        <translation>Untere Gradientenschwelle</translation>
    </message>
    <message>
        <source>Hysteresis lower threshold on the Sobel magnitude (seed 001: 10).</source>
        <translation>Untere Hystereseschwelle auf dem Sobel-Betrag (Seed 001: 10).</translation>
    </message>
    <message>
        <source>Upper gradient threshold</source>
        <translation>Obere Gradientenschwelle</translation>
    </message>
    <message>
        <source>Hysteresis upper threshold (seed 001: 20).</source>
        <translation>Obere Hystereseschwelle (Seed 001: 20).</translation>
    </message>
    <message>
        <source>Link distance x</source>
        <translation>Verknüpfungsabstand x</translation>
    </message>
    <message>
        <source>Largest column difference of linked edge pixels (seed 001: 2).</source>
        <translation>Größter Spaltenabstand verknüpfter Kantenpixel (Seed 001: 2).</translation>
    </message>
    <message>
        <source>Link distance y</source>
        <translation>Verknüpfungsabstand y</translation>
    </message>
    <message>
        <source>Largest row difference of linked edge pixels (seed 001: 2).</source>
        <translation>Größter Zeilenabstand verknüpfter Kantenpixel (Seed 001: 2).</translation>
    </message>
    <message>
        <source>Link angle</source>
        <translation>Verknüpfungswinkel</translation>
    </message>
    <message>
        <source>Gradient directions of linked pixels differ by less (seed 001: 60).</source>
        <translation>Die Gradientenrichtungen verknüpfter Pixel unterscheiden sich um weniger (Seed 001: 60).</translation>
    </message>
    <message>
        <source>Shortest chain</source>
        <translation>Kürzeste Kette</translation>
    </message>
    <message>
        <source>Chains with fewer pixels are noise.</source>
        <translation>Ketten mit weniger Pixeln sind Rauschen.</translation>
    </message>
    <message>
        <source>Profile length</source>
        <translation>Profillänge</translation>
    </message>
    <message>
        <source>Length of the segment across each edge pixel along which the depth profile is read.</source>
        <translation>Länge der Strecke quer zu jedem Kantenpixel, entlang der das Tiefenprofil gelesen wird.</translation>
    </message>
    <message>
        <source>Largest depth step</source>
        <translation>Größter Tiefensprung</translation>
    </message>
    <message>
        <source>A larger jump between neighbouring profile points is a silhouette, not a seam.</source>
        <translation>Ein größerer Sprung zwischen benachbarten Profilpunkten ist eine Silhouette, keine Naht.</translation>
    </message>
    <message>
        <source>Smallest groove turn</source>
        <translation>Kleinste Fugenknickung</translation>
    </message>
    <message>
        <source>The two faces of a groove turn by at least this.</source>
        <translation>Die beiden Flanken einer Fuge knicken mindestens um diesen Winkel.</translation>
    </message>
    <message>
        <source>Smallest face angle</source>
        <translation>Kleinster Flankenwinkel</translation>
    </message>
    <message>
        <source>Each face of a groove makes at least this angle with the viewing rays.</source>
        <translation>Jede Flanke einer Fuge bildet mindestens diesen Winkel mit den Sehstrahlen.</translation>
    </message>
    <message>
        <source>Seam chain share</source>
        <translation>Anteil der Nahtkette</translation>
    </message>
    <message>
        <source>A seam chain has at least this share of its pixels on a groove.</source>
        <translation>Eine Nahtkette hat mindestens diesen Anteil ihrer Pixel auf einer Fuge.</translation>
    </message>
    <message>
        <source>Longest interpolation</source>
        <translation>Längste Interpolation</translation>
    </message>
    <message>
        <source>Longest run of chain pixels without a seam point that is interpolated along the chain.</source>
        <translation>Längster Abschnitt von Kettenpixeln ohne Nahtpunkt, der entlang der Kette interpoliert wird.</translation>
    </message>
    <message>
        <source>Largest deviation</source>
        <translation>Größte Abweichung</translation>
    </message>
    <message>
        <source>A seam point farther than this from the median of its neighbours along the chain (15 px either side) is dropped.</source>
        <translation>Ein Nahtpunkt, der weiter als dieser Wert vom Median seiner Nachbarn entlang der Kette (je 15 px) entfernt ist, wird verworfen.</translation>
    </message>
    <message>
        <source>Largest gap</source>
        <translation>Größte Lücke</translation>
    </message>
    <message>
        <source>Only the longest run of seam points without a gap over this is fitted.</source>
        <translation>Nur der längste Abschnitt von Nahtpunkten ohne eine Lücke über diesem Wert wird angepasst.</translation>
    </message>
    <message>
        <source>Output spacing</source>
        <translation>Ausgabeabstand</translation>
    </message>
    <message>
        <source>Distance between the output points along the curve.</source>
        <translation>Abstand der Ausgabepunkte entlang der Kurve.</translation>
    </message>
    <message>
        <source>Default (no hand-set ranges)</source>
        <translation>Standard (keine von Hand gesetzten Bereiche)</translation>
    </message>
    <message>
        <source>Seed 002 pipeline (for comparison)</source>
        <translation type="vanished">Seed-002-Pipeline (zum Vergleich)</translation>
    </message>
    <message>
        <source>Vendor (KUKA, Fanuc, Yaskawa)</source>
        <translation>Hersteller (KUKA, Fanuc, Yaskawa)</translation>
    </message>
    <message>
        <source>Paper (seed 003)</source>
        <translation type="vanished">Paper (Seed 003)</translation>
    </message>
    <message>
        <source>Origin PA, X towards PB, Z = (PB−PA) × (PC−PA), Y = Z × X: the robot&apos;s three-point user frame.</source>
        <translation>Ursprung PA, X Richtung PB, Z = (PB−PA) × (PC−PA), Y = Z × X: das Dreipunkt-Benutzerkoordinatensystem des Roboters.</translation>
    </message>
    <message>
        <source>Z = (PC−PA) × (PB−PA), as seed 003 writes it: the vendor frame turned 180° about X (Z and Y flipped).</source>
        <translation>Z = (PC−PA) × (PB−PA), wie Seed 003 es schreibt: das Herstellerkoordinatensystem um 180° um X gedreht (Z und Y gespiegelt).</translation>
    </message>
    <message>
        <source>Pipe intersection</source>
        <translation>Rohrverschneidung</translation>
    </message>
    <message>
        <source>Both pipes fitted, the intersection curve, the seam and the torch path round it.</source>
        <translation>Beide Rohre eingepasst, die Verschneidungskurve, die Naht und die Brennerbahn um sie herum.</translation>
    </message>
    <message>
        <source>Default (any kind, local normals corrected)</source>
        <translation>Standard (jede Art, lokale Normalen korrigiert)</translation>
    </message>
    <message>
        <source>Seed 001 (orthogonal, plane normals; for comparison)</source>
        <translation type="vanished">Seed 001 (orthogonal, Ebenennormalen; zum Vergleich)</translation>
    </message>
    <message>
        <source>default: the general intersection curve of any kind, torch normals from the local points corrected by the pipes&apos; curvature; paper001: seed 001&apos;s Eqs. 4-7 (orthogonal pipes only) and the local points&apos; plane normals.</source>
        <translation>default: die allgemeine Verschneidungskurve jeder Art, Brennernormalen aus den lokalen Punkten, korrigiert um die Krümmung der Rohre; paper001: Gl. 4-7 von Seed 001 (nur orthogonale Rohre) und die Ebenennormalen der lokalen Punkte.</translation>
    </message>
    <message>
        <source>Orthogonal within</source>
        <translation>Orthogonal innerhalb</translation>
    </message>
    <message>
        <source>Axes this close to 90 deg make an orthogonal intersection, further an oblique one.</source>
        <translation>Achsen so nahe an 90 Grad ergeben eine orthogonale Verschneidung, weiter entfernt eine schräge.</translation>
    </message>
    <message>
        <source>Offset from</source>
        <translation>Versatz ab</translation>
    </message>
    <message>
        <source>Axes further apart than this make an offset intersection.</source>
        <translation>Achsen, die weiter als dies voneinander entfernt sind, ergeben eine versetzte Verschneidung.</translation>
    </message>
    <message>
        <source>Seam band</source>
        <translation>Nahtband</translation>
    </message>
    <message>
        <source>Points within this distance of the model curve, on each pipe, place the observed seam and its normals.</source>
        <translation>Punkte innerhalb dieses Abstands von der Modellkurve, auf jedem Rohr, bestimmen die beobachtete Naht und ihre Normalen.</translation>
    </message>
    <message>
        <source>Seam sampling</source>
        <translation>Nahtabtastung</translation>
    </message>
    <message>
        <source>Spacing of the model curve&apos;s samples where the seam is observed.</source>
        <translation>Abstand der Abtastpunkte der Modellkurve, an denen die Naht beobachtet wird.</translation>
    </message>
    <message>
        <source>Control points of the closed cubic B-spline through the seam (seed 001: 10 for an open seam).</source>
        <translation>Kontrollpunkte des geschlossenen kubischen B-Splines durch die Naht (Seed 001: 10 für eine offene Naht).</translation>
    </message>
    <message>
        <source>Interpolated poses</source>
        <translation>Interpolierte Posen</translation>
    </message>
    <message>
        <source>Poses between neighbouring key frames: B-spline positions, Squad orientations (seed 001 §5: 10).</source>
        <translation>Posen zwischen benachbarten Schlüsselposen: B-Spline-Positionen, Squad-Orientierungen (Seed 001 §5: 10).</translation>
    </message>
    <message>
        <source>Largest torch step</source>
        <translation>Größter Brennerschritt</translation>
    </message>
    <message>
        <source>Key frames are added until the torch axis turns by no more than this between neighbouring poses (seed 001 §5.1: 0.2).</source>
        <translation>Schlüsselposen werden hinzugefügt, bis sich die Brennerachse zwischen benachbarten Posen um nicht mehr als diesen Wert dreht (Seed 001 §5.1: 0,2).</translation>
    </message>
    <message>
        <source>Overlap</source>
        <translation>Überlappung</translation>
    </message>
    <message>
        <source>The closed weld runs on past its start by this angle round the branch.</source>
        <translation>Die geschlossene Naht läuft um diesen Winkel um das Abzweigrohr über ihren Anfang hinaus.</translation>
    </message>
    <message>
        <source>Angle of the torch from the main pipe towards the branch; 0 = on the bisector of the two surfaces.</source>
        <translation>Winkel des Brenners vom Hauptrohr zum Abzweigrohr; 0 = auf der Winkelhalbierenden der beiden Flächen.</translation>
    </message>
    <message>
        <source>Groove planning</source>
        <translation>Fugenplanung</translation>
    </message>
    <message>
        <source>The groove&apos;s sections, its feature points Pt1-Pt4 and a multi-layer, multi-bead torch path with the travel speed following the groove&apos;s area.</source>
        <translation>Die Schnitte der Fuge, ihre Merkmalspunkte Pt1-Pt4 und eine mehrlagige Brennerbahn mit mehreren Raupen, deren Vorschub der Fugenfläche folgt.</translation>
    </message>
    <message>
        <source>Default (robust line fits, ray-projected ends)</source>
        <translation>Standard (robuste Geradenanpassungen, entlang der Sehstrahlen projizierte Enden)</translation>
    </message>
    <message>
        <source>Seed 003 (improved RANSAC, polynomials; for comparison)</source>
        <translation type="vanished">Seed 003 (verbessertes RANSAC, Polynome; zum Vergleich)</translation>
    </message>
    <message>
        <source>default: B-spline centreline re-centred on the sections, robust fits of the four lines (the bevels from a RANSAC start), the bevels&apos; ends on the points moved along their rays, cross-validated smoothing, the layout per section; paper003: seed 003&apos;s cubic centreline, improved RANSAC, 7th-order polynomials and the affine-mapped planar model.</source>
        <translation>default: B-Spline-Mittellinie, auf die Schnitte neu zentriert, robuste Anpassung der vier Geraden (die Flanken von einem RANSAC-Start aus), die Flankenenden auf den entlang ihrer Sehstrahlen verschobenen Punkten, kreuzvalidierte Glättung, Aufteilung je Schnitt; paper003: die kubische Mittellinie von Seed 003, verbessertes RANSAC, Polynome 7. Grades und das affin abgebildete ebene Modell.</translation>
    </message>
    <message>
        <source>Points this close to the plates&apos; top plane are its inliers.</source>
        <translation>Punkte, die so nah an der Oberseitenebene der Bleche liegen, sind ihre Inlier.</translation>
    </message>
    <message>
        <source>Section spacing</source>
        <translation>Schnittabstand</translation>
    </message>
    <message>
        <source>Arc length between neighbouring cutting planes (seed 003: 2).</source>
        <translation>Bogenlänge zwischen benachbarten Schnittebenen (Seed 003: 2).</translation>
    </message>
    <message>
        <source>Section slab</source>
        <translation>Schnittdicke</translation>
    </message>
    <message>
        <source>Thickness of the slab of points around each cutting plane that makes its profile (at most the section spacing uses each point once).</source>
        <translation>Dicke der Punktschicht um jede Schnittebene, die ihr Profil bildet (höchstens der Schnittabstand verwendet jeden Punkt einmal).</translation>
    </message>
    <message>
        <source>Opening at least</source>
        <translation>Öffnung mindestens</translation>
    </message>
    <message>
        <source>A section whose bevels open less than this is rejected (seed 003: 45 - 5).</source>
        <translation>Ein Schnitt, dessen Flanken sich weniger öffnen, wird verworfen (Seed 003: 45 - 5).</translation>
    </message>
    <message>
        <source>Opening at most</source>
        <translation>Öffnung höchstens</translation>
    </message>
    <message>
        <source>A section whose bevels open more than this is rejected (seed 003: 45 + 5).</source>
        <translation>Ein Schnitt, dessen Flanken sich weiter öffnen, wird verworfen (Seed 003: 45 + 5).</translation>
    </message>
    <message>
        <source>Depth at least</source>
        <translation>Tiefe mindestens</translation>
    </message>
    <message>
        <source>A shallower section is rejected (seed 003: 8); points deeper than the largest depth are not the groove&apos;s.</source>
        <translation>Ein flacherer Schnitt wird verworfen (Seed 003: 8); Punkte tiefer als die größte Tiefe gehören nicht zur Fuge.</translation>
    </message>
    <message>
        <source>Depth at most</source>
        <translation>Tiefe höchstens</translation>
    </message>
    <message>
        <source>A deeper section is rejected (seed 003: 12).</source>
        <translation>Ein tieferer Schnitt wird verworfen (Seed 003: 12).</translation>
    </message>
    <message>
        <source>Width at most</source>
        <translation>Breite höchstens</translation>
    </message>
    <message>
        <source>A section wider than this at the top (Pt1 to Pt4) is rejected.</source>
        <translation>Ein Schnitt, der oben (Pt1 bis Pt4) breiter ist, wird verworfen.</translation>
    </message>
    <message>
        <source>Smoothing window</source>
        <translation>Glättungsfenster</translation>
    </message>
    <message>
        <source>Sections each side in the local regression that smooths the feature points along the seam; 0 = chosen by cross-validation (default method only).</source>
        <translation>Schnitte je Seite in der lokalen Regression, die die Merkmalspunkte entlang der Naht glättet; 0 = durch Kreuzvalidierung gewählt (nur Standardverfahren).</translation>
    </message>
    <message>
        <source>Standard bead area</source>
        <translation>Standard-Raupenquerschnitt</translation>
    </message>
    <message>
        <source>Cross-section of one bead at the standard speed (seed 003: 13.0 mm2 at 200 A, 22 V, 6.0 mm/s); sets the number of beads.</source>
        <translation>Querschnitt einer Raupe bei Standardvorschub (Seed 003: 13,0 mm2 bei 200 A, 22 V, 6,0 mm/s); bestimmt die Anzahl der Raupen.</translation>
    </message>
    <message>
        <source>Layers</source>
        <translation>Lagen</translation>
    </message>
    <message>
        <source>Layers of beads; 0 = from the groove&apos;s area (layer k holding about k beads).</source>
        <translation>Lagen der Raupen; 0 = aus der Fugenfläche (Lage k mit etwa k Raupen).</translation>
    </message>
    <message>
        <source>Beads per layer</source>
        <translation>Raupen je Lage</translation>
    </message>
    <message>
        <source>The layout, root first, e.g. 1,2,3 (seed 003: 3 layers, 6 passes); empty = from the area and the layers.</source>
        <translation>Die Aufteilung, Wurzel zuerst, z. B. 1,2,3 (Seed 003: 3 Lagen, 6 Raupen); leer = aus Fläche und Lagen.</translation>
    </message>
    <message>
        <source>Torch angle</source>
        <translation>Brennerwinkel</translation>
    </message>
    <message>
        <source>Rotation of the torch about the seam from each bead&apos;s axis (seed 003: alpha = 10).</source>
        <translation>Drehung des Brenners um die Naht gegenüber der Achse jeder Raupe (Seed 003: alpha = 10).</translation>
    </message>
    <message>
        <source>Travel speed of a standard bead (seed 003: 6.0 mm/s).</source>
        <translation>Vorschub einer Standardraupe (Seed 003: 6,0 mm/s).</translation>
    </message>
    <message>
        <source>Compensate beyond</source>
        <translation>Ausgleichen ab</translation>
    </message>
    <message>
        <source>The speed changes where a bead&apos;s area departs from the standard one by more than this fraction.</source>
        <translation>Der Vorschub ändert sich, wo der Querschnitt einer Raupe um mehr als diesen Anteil vom Standard abweicht.</translation>
    </message>
    <message>
        <source>Slowest</source>
        <translation>Langsamster</translation>
    </message>
    <message>
        <source>The process&apos; slowest travel speed.</source>
        <translation>Der langsamste Vorschub des Prozesses.</translation>
    </message>
    <message>
        <source>Fastest</source>
        <translation>Schnellster</translation>
    </message>
    <message>
        <source>The process&apos; fastest travel speed.</source>
        <translation>Der schnellste Vorschub des Prozesses.</translation>
    </message>
    <message>
        <source>Groove depth at the end</source>
        <translation>Fugentiefe am Ende</translation>
    </message>
    <message>
        <source>Bevel depth at the groove&apos;s far end; it changes linearly from depth_mm (0: the same depth all along).</source>
        <translation>Flankentiefe am fernen Ende der Fuge; sie ändert sich linear ab depth_mm (0: überall dieselbe Tiefe).</translation>
    </message>
    <message>
        <source>Match to CAD</source>
        <translation>Abgleich mit CAD</translation>
    </message>
    <message>
        <source>Finds which model seam of the library an observed seam is, where the part lies, and moves the model&apos;s complete path onto it.</source>
        <translation>Findet, welche Modellnaht der Bibliothek eine beobachtete Naht ist und wo das Bauteil liegt, und legt die vollständige Bahn des Modells auf das Bauteil.</translation>
    </message>
    <message>
        <source>Point-to-curve ICP from a global start (robust)</source>
        <translation>Punkt-zu-Kurve-ICP aus einem globalen Start (robust)</translation>
    </message>
    <message>
        <source>Point-to-point ICP, model to observation (comparison)</source>
        <translation>Punkt-zu-Punkt-ICP, Modell zur Beobachtung (Vergleich)</translation>
    </message>
    <message>
        <source>default: the observation slid along each model&apos;s arc length for a start, then ICP on the distance to the model curve with robust weights, scored by the truncated distance; paper004: the ICP of Gao et al. (seed 004 §3.5), nearest points from the model to the observation, scored by its Dist (Eq. 26).</source>
        <translation>default: die Beobachtung für einen Start entlang der Bogenlänge jedes Modells verschoben, dann ICP auf dem Abstand zur Modellkurve mit robusten Gewichten, bewertet mit dem gekappten Abstand; paper004: das ICP von Gao et al. (Seed 004 §3.5), nächste Punkte vom Modell zur Beobachtung, bewertet mit dessen Dist (Gl. 26).</translation>
    </message>
    <message>
        <source>Pair distance</source>
        <translation>Paarabstand</translation>
    </message>
    <message>
        <source>Pairs of points farther apart than this are left out of an ICP step (seed 004&apos;s threshold on d_i).</source>
        <translation>Punktpaare, die weiter als dies auseinanderliegen, bleiben bei einem ICP-Schritt außen vor (die Schwelle von Seed 004 für d_i).</translation>
    </message>
    <message>
        <source>Inlier distance</source>
        <translation>Inlier-Abstand</translation>
    </message>
    <message>
        <source>An observed point this close to the matched model is an inlier; farther ones count as this distance in the score.</source>
        <translation>Ein beobachteter Punkt, der so nah am zugeordneten Modell liegt, ist ein Inlier; weiter entfernte zählen in der Bewertung mit diesem Abstand.</translation>
    </message>
    <message>
        <source>Iterations</source>
        <translation>Iterationen</translation>
    </message>
    <message>
        <source>The most ICP iterations per model.</source>
        <translation>Höchstens so viele ICP-Iterationen je Modell.</translation>
    </message>
    <message>
        <source>Tolerance</source>
        <translation>Toleranz</translation>
    </message>
    <message>
        <source>ICP stops when a step moves no point farther than this (paper004: when the pairs&apos; RMS error falls below it).</source>
        <translation>ICP hält an, wenn ein Schritt keinen Punkt weiter als dies verschiebt (paper004: wenn der RMS-Fehler der Paare darunter fällt).</translation>
    </message>
    <message>
        <source>Starts</source>
        <translation>Starts</translation>
    </message>
    <message>
        <source>The best placements along each model&apos;s length that ICP starts from (default method).</source>
        <translation>Die besten Lagen entlang der Länge jedes Modells, von denen ICP startet (Methode default).</translation>
    </message>
    <message>
        <source>Seen from the front</source>
        <translation>Von vorn gesehen</translation>
    </message>
    <message>
        <source>Leave out placements that would have the camera see the seam from behind the part (the model&apos;s torch approach pointing at the camera); turn off when the observed seam is not in a camera frame.</source>
        <translation>Lagen auslassen, bei denen die Kamera die Naht von hinter dem Bauteil sähe (die Brenneranfahrt des Modells zeigt auf die Kamera); ausschalten, wenn die beobachtete Naht nicht in einem Kamerakoordinatensystem vorliegt.</translation>
    </message>
    <message>
        <source>Ambiguity margin</source>
        <translation>Mehrdeutigkeitsspanne</translation>
    </message>
    <message>
        <source>A second model whose score is within this fraction of the best one&apos;s is reported as an ambiguous match.</source>
        <translation>Ein zweites Modell, dessen Bewertung innerhalb dieses Anteils der besten liegt, wird als mehrdeutige Zuordnung gemeldet.</translation>
    </message>
    <message>
        <source>The field to cut: x, y, z, intensity, r, g, b, normal_x/y/z, label or distance.</source>
        <translation>Das zu schneidende Feld: x, y, z, intensity, r, g, b, normal_x/y/z, label oder distance.</translation>
    </message>
    <message>
        <source>Model seam from a plan</source>
        <translation>Modellnaht aus einem Plan</translation>
    </message>
    <message>
        <source>A library model made from an earlier plan&apos;s first arc weld.</source>
        <translation>Ein Bibliotheksmodell aus der ersten Lichtbogennaht eines früheren Plans.</translation>
    </message>
    <message>
        <source>How far the plan&apos;s tool centre point is from the seam, up the torch axis: the model&apos;s seam is that far along the tool&apos;s Z from each pose.</source>
        <translation>Abstand des Werkzeugmittelpunkts des Plans von der Naht, entlang der Brennerachse nach oben: die Naht des Modells liegt so weit entlang der Z-Achse des Werkzeugs von jeder Pose.</translation>
    </message>
    <message>
        <source>Tack welds</source>
        <translation>Heftnähte</translation>
    </message>
    <message>
        <source>Tack welds holding the rib on its far side: this many short fillets (10 mm long, 3 mm legs) spread along the joint.</source>
        <translation>Heftnähte, die die Rippe auf ihrer Rückseite halten: so viele kurze Kehlnähte (10 mm lang, 3 mm Schenkel), verteilt entlang des Stoßes.</translation>
    </message>
    <message>
        <source>Second part</source>
        <translation>Zweites Teil</translation>
    </message>
    <message>
        <source>Another plate in view, 10 mm beside the base plate&apos;s far edge: as long as the weld, 60 mm wide and 6 mm thicker, on the same table.</source>
        <translation>Eine weitere Platte im Bild, 10 mm neben der hinteren Kante der Grundplatte: so lang wie die Naht, 60 mm breit und 6 mm dicker, auf demselben Tisch.</translation>
    </message>
    <message>
        <source>Seam from a stereo pair</source>
        <translation>Naht aus einem Stereopaar</translation>
    </message>
    <message>
        <source>Rectification, edge chains, sparse NCC matching along the rows, triangulation, point filtering and a B-spline (seed 004 §3).</source>
        <translation>Rektifizierung, Kantenketten, dünnes NCC-Matching entlang der Zeilen, Triangulation, Punktfilterung und ein B-Spline (Seed 004 §3).</translation>
    </message>
    <message>
        <source>default: matches off the chain&apos;s median disparity dropped, the dark line&apos;s centre triangulated; paper004: seed 004&apos;s rules (lowest cost per row of a chain, each right pixel once).</source>
        <translation>default: Zuordnungen abseits der medianen Disparität der Kette werden verworfen, die Mitte der dunklen Linie wird trianguliert; paper004: die Regeln von Seed 004 (geringste Kosten je Zeile einer Kette, jedes rechte Pixel nur einmal).</translation>
    </message>
    <message>
        <source>Nearest depth</source>
        <translation>Kleinste Tiefe</translation>
    </message>
    <message>
        <source>The seam is no nearer to the left camera than this: the largest disparity searched.</source>
        <translation>Die Naht ist nicht näher an der linken Kamera als dies: die größte gesuchte Disparität.</translation>
    </message>
    <message>
        <source>Farthest depth</source>
        <translation>Größte Tiefe</translation>
    </message>
    <message>
        <source>The seam is no farther from the left camera than this: the smallest disparity searched.</source>
        <translation>Die Naht ist nicht weiter von der linken Kamera entfernt als dies: die kleinste gesuchte Disparität.</translation>
    </message>
    <message>
        <source>Matching window</source>
        <translation>Korrelationsfenster</translation>
    </message>
    <message>
        <source>Side of the square window of the NCC (seed 004 Eq. 7); an even value is taken one larger.</source>
        <translation>Seitenlänge des quadratischen NCC-Fensters (Seed 004 Gl. 7); ein gerader Wert wird um eins vergrößert.</translation>
    </message>
    <message>
        <source>Smallest correlation</source>
        <translation>Kleinste Korrelation</translation>
    </message>
    <message>
        <source>A best match with a lower NCC is no match.</source>
        <translation>Eine beste Zuordnung mit kleinerer NCC gilt nicht als Zuordnung.</translation>
    </message>
    <message>
        <source>Left-right tolerance</source>
        <translation>Links-rechts-Toleranz</translation>
    </message>
    <message>
        <source>The right pixel&apos;s best match back in the left image lies at most this far from the left pixel.</source>
        <translation>Die beste Rückzuordnung des rechten Pixels im linken Bild liegt höchstens so weit vom linken Pixel entfernt.</translation>
    </message>
    <message>
        <source>Seam line width</source>
        <translation>Breite der Nahtlinie</translation>
    </message>
    <message>
        <source>The seam&apos;s dark line is narrower than this along an image row.</source>
        <translation>Die dunkle Linie der Naht ist entlang einer Bildzeile schmaler als dies.</translation>
    </message>
    <message>
        <source>Seam line contrast</source>
        <translation>Kontrast der Nahtlinie</translation>
    </message>
    <message>
        <source>The row&apos;s grey value rises by at least this on both sides of the seam&apos;s dark line.</source>
        <translation>Der Grauwert der Zeile steigt auf beiden Seiten der dunklen Nahtlinie um mindestens so viel an.</translation>
    </message>
    <message>
        <source>Largest disparity deviation</source>
        <translation>Größte Disparitätsabweichung</translation>
    </message>
    <message>
        <source>default: a match farther than this from the median disparity of its neighbours along the chain is dropped.</source>
        <translation>default: Eine Zuordnung, die weiter als dies von der medianen Disparität ihrer Nachbarn entlang der Kette abweicht, wird verworfen.</translation>
    </message>
    <message>
        <source>Clutter objects</source>
        <translation>Störobjekte</translation>
    </message>
    <message>
        <source>Clamps and fixtures painted into the image (bars with a bolt head, and round fixtures), each with its cast shadow; about half lie across the seam and hide it there (labelled background). The organised cloud does not see them.</source>
        <translation>Spannzeuge und Vorrichtungen, ins Bild gemalt (Leisten mit Schraubenkopf und runde Vorrichtungen), jede mit ihrem Schlagschatten; etwa die Hälfte liegt quer über der Naht und verdeckt sie dort (als Hintergrund gelabelt). Die organisierte Punktwolke sieht sie nicht.</translation>
    </message>
    <message>
        <source>Spatter dots</source>
        <translation>Spritzerpunkte</translation>
    </message>
    <message>
        <source>Bright and dark spatter dots (1-3 px) painted into the image, most of them near the seam; the labels under them do not change.</source>
        <translation>Helle und dunkle Spritzerpunkte (1–3 px), ins Bild gemalt, die meisten nahe der Naht; die Labels darunter ändern sich nicht.</translation>
    </message>
    <message>
        <source>Glare spots</source>
        <translation>Glanzlichter</translation>
    </message>
    <message>
        <source>Elongated bright reflections added to the image (up to saturation); the labels under them do not change.</source>
        <translation>Längliche helle Reflexe, dem Bild hinzugefügt (bis zur Sättigung); die Labels darunter ändern sich nicht.</translation>
    </message>
    <message>
        <source>Cables</source>
        <translation>Kabel</translation>
    </message>
    <message>
        <source>Dark curved cables or hoses (4-16 px thick) painted across the image, a seam-like distractor; they hide what lies under them (labelled background).</source>
        <translation>Dunkle gebogene Kabel oder Schläuche (4–16 px dick), quer durchs Bild gemalt, ein nahtähnlicher Störer; sie verdecken, was unter ihnen liegt (als Hintergrund gelabelt).</translation>
    </message>
    <message>
        <source>Weld segmentation network</source>
        <translation>Schweißnaht-Segmentierungsnetz</translation>
    </message>
    <message>
        <source>The weld&apos;s pixels found by a small U-Net trained on rendered frames (seed 003 §2.1), its region of interest and confidence.</source>
        <translation>Die Pixel der Naht, gefunden von einem kleinen, auf gerenderten Frames trainierten U-Net (Seed 003 §2.1), ihr interessierender Bereich und die Konfidenz.</translation>
    </message>
    <message>
        <source>Mask probability</source>
        <translation>Masken-Wahrscheinlichkeit</translation>
    </message>
    <message>
        <source>A pixel is weld where the network&apos;s probability is at least this.</source>
        <translation>Ein Pixel gehört zur Naht, wo die Wahrscheinlichkeit des Netzes mindestens diesen Wert erreicht.</translation>
    </message>
    <message>
        <source>ROI margin</source>
        <translation>ROI-Rand</translation>
    </message>
    <message>
        <source>The region of interest is the mask&apos;s bounding box enlarged by this share of its size on each side (seed 003: 5 %).</source>
        <translation>Der interessierende Bereich ist der umschließende Rahmen der Maske, auf jeder Seite um diesen Anteil seiner Größe erweitert (Seed 003: 5 %).</translation>
    </message>
    <message>
        <source>Smallest mask part</source>
        <translation>Kleinster Maskenteil</translation>
    </message>
    <message>
        <source>Connected parts of the mask holding less than this share of its pixels are dropped (specks of spatter or glare).</source>
        <translation>Zusammenhängende Teile der Maske mit weniger als diesem Anteil ihrer Pixel werden verworfen (Spritzer- oder Glanzflecken).</translation>
    </message>
    <message>
        <source>Weld skeleton</source>
        <translation>Nahtskelett</translation>
    </message>
    <message>
        <source>Zhang-Suen thinning of the weld mask, its main path, smoothing, equal arc-length samples and their 3x3 median depth (seed 003 §2.1.3).</source>
        <translation>Zhang-Suen-Verdünnung der Nahtmaske, ihr Hauptpfad, Glättung, Stützpunkte in gleichem Bogenlängenabstand und ihre 3×3-Mediantiefe (Seed 003 §2.1.3).</translation>
    </message>
    <message>
        <source>default: a least-squares cubic B-spline along the main path; paper003: one cubic polynomial over the normalised arc length (seed 003 §2.2.1).</source>
        <translation>default: ein kubischer Ausgleichs-B-Spline entlang des Hauptpfads; paper003: ein kubisches Polynom über der normierten Bogenlänge (Seed 003 §2.2.1).</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>Stützpunkte</translation>
    </message>
    <message>
        <source>Points at equal arc length along the skeleton (seed 003: 100).</source>
        <translation>Punkte in gleichem Bogenlängenabstand entlang des Skeletts (Seed 003: 100).</translation>
    </message>
    <message>
        <source>Shortest skeleton</source>
        <translation>Kürzestes Skelett</translation>
    </message>
    <message>
        <source>A mask whose skeleton&apos;s main path is shorter is refused.</source>
        <translation>Eine Maske, deren Skelett-Hauptpfad kürzer ist, wird abgelehnt.</translation>
    </message>
    <message>
        <source>Region growing and FPFH (for comparison)</source>
        <translation>Regionenwachstum und FPFH (zum Vergleich)</translation>
    </message>
    <message>
        <source>T-joint inspection, region growing and FPFH</source>
        <translation>T-Stoß-Prüfung, Regionenwachstum und FPFH</translation>
    </message>
    <message>
        <source>Scan to method frame</source>
        <translation>Scan ins Koordinatensystem des Verfahrens</translation>
    </message>
    <message>
        <source>Default</source>
        <translation>Standard</translation>
    </message>
    <message>
        <source>Line clustering</source>
        <translation>Liniengruppierung</translation>
    </message>
    <message>
        <source>Lines: pass-through field</source>
        <translation>Linien: Durchlassfeld</translation>
    </message>
    <message>
        <source>Lines: pass-through minimum</source>
        <translation>Linien: Durchlass-Minimum</translation>
    </message>
    <message>
        <source>Lines: pass-through maximum</source>
        <translation>Linien: Durchlass-Maximum</translation>
    </message>
    <message>
        <source>Lines: plane threshold</source>
        <translation>Linien: Ebenenschwelle</translation>
    </message>
    <message>
        <source>Lines: plane iterations</source>
        <translation>Linien: Ebeneniterationen</translation>
    </message>
    <message>
        <source>Lines: line threshold</source>
        <translation>Linien: Linienschwelle</translation>
    </message>
    <message>
        <source>Lines: line iterations</source>
        <translation>Linien: Linieniterationen</translation>
    </message>
    <message>
        <source>Lines: outlier radius</source>
        <translation>Linien: Ausreißerradius</translation>
    </message>
    <message>
        <source>Lines: outlier neighbours</source>
        <translation>Linien: Ausreißernachbarn</translation>
    </message>
    <message>
        <source>Orthogonal pipes, plane normals (for comparison)</source>
        <translation>Orthogonale Rohre, Ebenennormalen (zum Vergleich)</translation>
    </message>
    <message>
        <source>Improved RANSAC and polynomials (for comparison)</source>
        <translation>Verbessertes RANSAC und Polynome (zum Vergleich)</translation>
    </message>
    <message>
        <source>Deepest pixel</source>
        <translation>Tiefstes Pixel</translation>
    </message>
    <message>
        <source>NCC matching</source>
        <translation>NCC-Zuordnung</translation>
    </message>
    <message>
        <source>Regularised cubic</source>
        <translation>Regularisiertes kubisches Polynom</translation>
    </message>
    <message>
        <source>Z flipped (Z = (PC−PA) × (PB−PA))</source>
        <translation>Z umgedreht (Z = (PC−PA) × (PB−PA))</translation>
    </message>
    <message>
        <source>Control chart</source>
        <translation>Regelkarte</translation>
    </message>
    <message>
        <source>A Shewhart control chart of one recorded quantity with run rules and process capability.</source>
        <translation>Eine Shewhart-Regelkarte einer aufgezeichneten Größe mit Regeln und Prozessfähigkeit.</translation>
    </message>
    <message>
        <source>Chart</source>
        <translation>Karte</translation>
    </message>
    <message>
        <source>Individuals and moving range</source>
        <translation>Einzelwerte und gleitende Spannweite</translation>
    </message>
    <message>
        <source>X-bar and R</source>
        <translation>X-quer und R</translation>
    </message>
    <message>
        <source>One point per inspection; sigma from the moving range.</source>
        <translation>Ein Punkt je Prüfung; Sigma aus der gleitenden Spannweite.</translation>
    </message>
    <message>
        <source>One point per subgroup of consecutive inspections; sigma from the mean range.</source>
        <translation>Ein Punkt je Untergruppe aufeinanderfolgender Prüfungen; Sigma aus der mittleren Spannweite.</translation>
    </message>
    <message>
        <source>Which Shewhart chart to draw.</source>
        <translation>Welche Shewhart-Karte gezeichnet wird.</translation>
    </message>
    <message>
        <source>Subgroup size</source>
        <translation>Untergruppengröße</translation>
    </message>
    <message>
        <source>Consecutive inspections per subgroup of the X-bar and R chart.</source>
        <translation>Aufeinanderfolgende Prüfungen je Untergruppe der X-quer/R-Karte.</translation>
    </message>
    <message>
        <source>Run rules</source>
        <translation>Regeln</translation>
    </message>
    <message>
        <source>Nelson (8 rules)</source>
        <translation>Nelson (8 Regeln)</translation>
    </message>
    <message>
        <source>Western Electric (4 rules)</source>
        <translation>Western Electric (4 Regeln)</translation>
    </message>
    <message>
        <source>The rules that flag a process out of control.</source>
        <translation>Die Regeln, die einen Prozess als außer Kontrolle markieren.</translation>
    </message>
    <message>
        <source>Baseline from</source>
        <translation>Basis ab</translation>
    </message>
    <message>
        <source>The first chart point (1 = the oldest) of the stretch the control limits are computed from.</source>
        <translation>Der erste Kartenpunkt (1 = der älteste) des Abschnitts, aus dem die Eingriffsgrenzen berechnet werden.</translation>
    </message>
    <message>
        <source>Baseline points</source>
        <translation>Basispunkte</translation>
    </message>
    <message>
        <source>How many chart points the control limits come from; 0 = all from the first.</source>
        <translation>Aus wie vielen Kartenpunkten die Eingriffsgrenzen stammen; 0 = alle ab dem ersten.</translation>
    </message>
    <message>
        <source>Lower specification limit</source>
        <translation>Untere Spezifikationsgrenze</translation>
    </message>
    <message>
        <source>In the quantity&apos;s unit; empty = none, or the standard&apos;s when one is chosen.</source>
        <translation>In der Einheit der Größe; leer = keine, oder die der Norm, wenn eine gewählt ist.</translation>
    </message>
    <message>
        <source>Upper specification limit</source>
        <translation>Obere Spezifikationsgrenze</translation>
    </message>
    <message>
        <source>Limits from</source>
        <translation>Grenzen aus</translation>
    </message>
    <message>
        <source>Given limits only</source>
        <translation>Nur angegebene Grenzen</translation>
    </message>
    <message>
        <source>ISO 5817 at the quality level</source>
        <translation>ISO 5817 in der Bewertungsgruppe</translation>
    </message>
    <message>
        <source>AWS D1.1 (statically loaded)</source>
        <translation>AWS D1.1 (statisch belastet)</translation>
    </message>
    <message>
        <source>Specification limits from a weld standard&apos;s table at the level and nominal sizes (throat about the nominal throat, legs about the nominal leg).</source>
        <translation>Spezifikationsgrenzen aus der Tabelle einer Schweißnorm bei Bewertungsgruppe und Nennmaßen (Nahtdicke um die Nenn-Nahtdicke, Schenkel um den Nenn-Schenkel).</translation>
    </message>
</context>
<context>
    <name>wb::PlanningPage</name>
    <message>
        <source>Planning… %1</source>
        <translation>Planung… %1</translation>
    </message>
    <message>
        <source>Plan a steel mesh from the scan, or open a plan file.</source>
        <translation type="vanished">Planen Sie eine Stahlmatte aus dem Scan oder öffnen Sie eine Plandatei.</translation>
    </message>
    <message>
        <source>Steel mesh from the scan</source>
        <translation type="vanished">Stahlmatte aus dem Scan</translation>
    </message>
    <message>
        <source>Open scan…</source>
        <translation>Scan öffnen…</translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>Planen</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Plan file</source>
        <translation>Plandatei</translation>
    </message>
    <message>
        <source>Open plan…</source>
        <translation>Plan öffnen…</translation>
    </message>
    <message>
        <source>Save plan…</source>
        <translation>Plan speichern…</translation>
    </message>
    <message>
        <source>Export program…</source>
        <translation>Programm exportieren…</translation>
    </message>
    <message>
        <source>%1 spot weld &amp;nbsp; %2 arc weld (path) &amp;nbsp; %3 upper bar &amp;nbsp; %4 lower bar &amp;nbsp; torch frame at each pose: x red, y green, z blue (towards the work); cone: the torch at the start; numbers: weld order</source>
        <translation>%1 Punktschweißung &amp;nbsp; %2 Lichtbogennaht (Bahn) &amp;nbsp; %3 oberer Stab &amp;nbsp; %4 unterer Stab &amp;nbsp; Brennerkoordinatensystem in jeder Pose: x rot, y grün, z blau (zum Werkstück); Kegel: der Brenner am Anfang; Zahlen: Schweißreihenfolge</translation>
    </message>
    <message>
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <source>Weld</source>
        <translation>Naht</translation>
    </message>
    <message>
        <source>Process</source>
        <translation>Verfahren</translation>
    </message>
    <message>
        <source>Poses</source>
        <translation>Posen</translation>
    </message>
    <message>
        <source>Length (mm)</source>
        <translation>Länge (mm)</translation>
    </message>
    <message>
        <source>Speed (mm/s)</source>
        <translation>Geschwindigkeit (mm/s)</translation>
    </message>
    <message>
        <source>Upper bar</source>
        <translation>Oberer Stab</translation>
    </message>
    <message>
        <source>Lower bar</source>
        <translation>Unterer Stab</translation>
    </message>
    <message>
        <source>Gap (mm)</source>
        <translation>Spalt (mm)</translation>
    </message>
    <message>
        <source>Passes</source>
        <translation>Lagen</translation>
    </message>
    <message>
        <source>P (mm)</source>
        <translation>P (mm)</translation>
    </message>
    <message>
        <source>Crossings</source>
        <translation>Kreuzungen</translation>
    </message>
    <message>
        <source>Welds</source>
        <translation>Nähte</translation>
    </message>
    <message>
        <source>No scan: open one, or load one in the main window.</source>
        <translation>Kein Scan: Öffnen Sie einen oder laden Sie einen im Hauptfenster.</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(keine)</translation>
    </message>
    <message>
        <source>Reading %1…</source>
        <translation>%1 wird gelesen…</translation>
    </message>
    <message>
        <source>No scan.</source>
        <translation>Kein Scan.</translation>
    </message>
    <message>
        <source>(unnamed)</source>
        <translation>(unbenannt)</translation>
    </message>
    <message>
        <source>Scan: %1 (%2 points)</source>
        <translation>Scan: %1 (%2 Punkte)</translation>
    </message>
    <message>
        <source>New scan: plan it again.</source>
        <translation>Neuer Scan: bitte neu planen.</translation>
    </message>
    <message>
        <source>Clouds (%1);;All files (*)</source>
        <translation>Punktwolken (%1);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Open a scan of the mesh</source>
        <translation>Scan der Stahlmatte öffnen</translation>
    </message>
    <message>
        <source>Planning…</source>
        <translation>Planung…</translation>
    </message>
    <message>
        <source>The scan changed while planning: plan it again.</source>
        <translation>Der Scan hat sich während der Planung geändert: bitte neu planen.</translation>
    </message>
    <message>
        <source>Cancelled: the plan shown is the previous one.</source>
        <translation>Abgebrochen: Der angezeigte Plan ist der vorherige.</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>Abgebrochen.</translation>
    </message>
    <message>
        <source>No plan: %1</source>
        <translation>Kein Plan: %1</translation>
    </message>
    <message>
        <source>%1 bars (%2 upper), %3 crossings: %4 spot, %5 arc welds (gap limit %6 mm).</source>
        <translation>%1 Stäbe (%2 oben), %3 Kreuzungen: %4 Punkt-, %5 Lichtbogennähte (Spaltgrenze %6 mm).</translation>
    </message>
    <message>
        <source>Plan not opened: %1</source>
        <translation>Plan nicht geöffnet: %1</translation>
    </message>
    <message>
        <source>%1: %2 welds in the frame &quot;%3&quot;, drawn in the scan&apos;s coordinates.</source>
        <translation>%1: %2 Nähte im Koordinatensystem „%3“, gezeichnet in den Koordinaten des Scans.</translation>
    </message>
    <message>
        <source>Open plan</source>
        <translation>Plan öffnen</translation>
    </message>
    <message>
        <source>Plans (*.json);;All files (*)</source>
        <translation>Pläne (*.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Nothing to save: plan the mesh or open a plan first.</source>
        <translation>Nichts zu speichern: Planen Sie zuerst die Matte oder öffnen Sie einen Plan.</translation>
    </message>
    <message>
        <source>Plan not saved: %1</source>
        <translation>Plan nicht gespeichert: %1</translation>
    </message>
    <message>
        <source>Plan saved to %1.</source>
        <translation>Plan in %1 gespeichert.</translation>
    </message>
    <message>
        <source>Save plan</source>
        <translation>Plan speichern</translation>
    </message>
    <message>
        <source>(the planned mesh)</source>
        <translation>(die geplante Matte)</translation>
    </message>
    <message>
        <source>spot</source>
        <translation>Punkt</translation>
    </message>
    <message>
        <source>arc</source>
        <translation>Lichtbogen</translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>bar %1</source>
        <translation>Stab %1</translation>
    </message>
    <message>
        <source>weld %1 (%2)</source>
        <translation>Naht %1 (%2)</translation>
    </message>
    <message>
        <source>Robot frame</source>
        <translation>Roboterkoordinatensystem</translation>
    </message>
    <message>
        <source>Camera (no calibration)</source>
        <translation>Kamera (keine Kalibrierung)</translation>
    </message>
    <message>
        <source>Hand-eye result + shooting pose</source>
        <translation>Hand-Auge-Ergebnis + Aufnahmepose</translation>
    </message>
    <message>
        <source>UCS result (user frame)</source>
        <translation>UCS-Ergebnis (Benutzerkoordinatensystem)</translation>
    </message>
    <message>
        <source>a hand-eye result (JSON)</source>
        <translation>ein Hand-Auge-Ergebnis (JSON)</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Durchsuchen…</translation>
    </message>
    <message>
        <source>Hand-eye:</source>
        <translation>Hand-Auge:</translation>
    </message>
    <message>
        <source>The shooting pose base_T_gripper: the flange in the robot base when the scan was taken, comma-separated values of the convention beside (eye-in-hand only).</source>
        <translation>Die Aufnahmepose base_T_gripper: der Flansch in der Roboterbasis, als der Scan aufgenommen wurde, kommagetrennte Werte in der Konvention daneben (nur Eye-in-Hand).</translation>
    </message>
    <message>
        <source>The pose convention of the shooting pose (see README: pose conventions).</source>
        <translation>Die Posenkonvention der Aufnahmepose (siehe README: Posenkonventionen).</translation>
    </message>
    <message>
        <source>Shooting pose:</source>
        <translation>Aufnahmepose:</translation>
    </message>
    <message>
        <source>a UCS result with taught points (JSON)</source>
        <translation>ein UCS-Ergebnis mit geteachten Punkten (JSON)</translation>
    </message>
    <message>
        <source>UCS:</source>
        <translation>UCS:</translation>
    </message>
    <message>
        <source>Open a hand-eye result</source>
        <translation>Hand-Auge-Ergebnis öffnen</translation>
    </message>
    <message>
        <source>Open a UCS result</source>
        <translation>UCS-Ergebnis öffnen</translation>
    </message>
    <message>
        <source>Results (*.json);;All files (*)</source>
        <translation>Ergebnisse (*.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>choose a hand-eye result file.</source>
        <translation>Wählen Sie eine Hand-Auge-Ergebnisdatei.</translation>
    </message>
    <message>
        <source>type the shooting pose (the flange in the robot base when the scan was taken).</source>
        <translation>Geben Sie die Aufnahmepose ein (der Flansch in der Roboterbasis, als der Scan aufgenommen wurde).</translation>
    </message>
    <message>
        <source>hand-eye %1 (eye-in-hand) at the shooting pose %2 (%3)</source>
        <translation>Hand-Auge %1 (Eye-in-Hand) in der Aufnahmepose %2 (%3)</translation>
    </message>
    <message>
        <source>hand-eye %1 (eye-to-hand)</source>
        <translation>Hand-Auge %1 (Eye-to-Hand)</translation>
    </message>
    <message>
        <source>choose a UCS result file.</source>
        <translation>Wählen Sie eine UCS-Ergebnisdatei.</translation>
    </message>
    <message>
        <source>the user frame taught in %1</source>
        <translation>das in %1 geteachte Benutzerkoordinatensystem</translation>
    </message>
    <message>
        <source>The plan file is in its own frame &quot;%1&quot;: the calibration above does not apply to it.</source>
        <translation>Die Plandatei liegt in ihrem eigenen Koordinatensystem „%1“: Die Kalibrierung oben gilt nicht für sie.</translation>
    </message>
    <message>
        <source>The plan is in the camera frame: not calibrated, a robot program would send the robot to the wrong place.</source>
        <translation>Der Plan liegt im Kamerakoordinatensystem: nicht kalibriert, ein Roboterprogramm würde den Roboter an die falsche Stelle schicken.</translation>
    </message>
    <message>
        <source>Plans will be in the camera frame (not calibrated).</source>
        <translation>Pläne liegen im Kamerakoordinatensystem (nicht kalibriert).</translation>
    </message>
    <message>
        <source>The plan is in the frame &quot;%1&quot;: %2.</source>
        <translation>Der Plan liegt im Koordinatensystem „%1“: %2.</translation>
    </message>
    <message>
        <source>Plans will be in the frame &quot;%1&quot;: %2.</source>
        <translation>Pläne liegen im Koordinatensystem „%1“: %2.</translation>
    </message>
    <message>
        <source>Calibration not used: %1</source>
        <translation>Kalibrierung nicht verwendet: %1</translation>
    </message>
    <message>
        <source>Plan a steel mesh or a pipe intersection from the scan, or open a plan file.</source>
        <translation type="vanished">Planen Sie eine Stahlmatte oder eine Rohrverschneidung aus dem Scan oder öffnen Sie eine Plandatei.</translation>
    </message>
    <message>
        <source>Plan from the scan</source>
        <translation>Planen aus dem Scan</translation>
    </message>
    <message>
        <source>Steel mesh (crossings, spot and arc welds)</source>
        <translation>Stahlmatte (Kreuzungen, Punkt- und Lichtbogennähte)</translation>
    </message>
    <message>
        <source>Pipe intersection (saddle seam round the branch)</source>
        <translation>Rohrverschneidung (Sattelnaht um das Abzweigrohr)</translation>
    </message>
    <message>
        <source>Torch tilt from the main pipe&apos;s normal</source>
        <translation>Brennerneigung gegen die Normale des Hauptrohrs</translation>
    </message>
    <message>
        <source>angle round the branch (deg)</source>
        <translation>Winkel um das Abzweigrohr (Grad)</translation>
    </message>
    <message>
        <source>tilt (deg)</source>
        <translation>Neigung (Grad)</translation>
    </message>
    <message>
        <source>Plan a pipe intersection to see the torch along the saddle.</source>
        <translation>Planen Sie eine Rohrverschneidung, um den Brenner entlang des Sattels zu sehen.</translation>
    </message>
    <message>
        <source>Observed seam&apos;s distance to the model curve</source>
        <translation>Abstand der beobachteten Naht zur Modellkurve</translation>
    </message>
    <message>
        <source>distance (mm)</source>
        <translation>Abstand (mm)</translation>
    </message>
    <message>
        <source>Where the camera saw the seam, its distance to the fitted pipes&apos; curve.</source>
        <translation>Wo die Kamera die Naht gesehen hat, ihr Abstand zur Kurve der eingepassten Rohre.</translation>
    </message>
    <message>
        <source>Pipe intersection</source>
        <translation>Rohrverschneidung</translation>
    </message>
    <message>
        <source>%1 arc weld (path) &amp;nbsp; %2 main pipe &amp;nbsp; %3 branch pipe &amp;nbsp; %4 model curve &amp;nbsp; %5 observed seam &amp;nbsp; torch frames: x red, y green, z blue (towards the work); cone: the torch at the start</source>
        <translation>%1 Lichtbogennaht (Bahn) &amp;nbsp; %2 Hauptrohr &amp;nbsp; %3 Abzweigrohr &amp;nbsp; %4 Modellkurve &amp;nbsp; %5 beobachtete Naht &amp;nbsp; Brennerkoordinatensysteme: x rot, y grün, z blau (zum Werkstück); Kegel: der Brenner am Anfang</translation>
    </message>
    <message>
        <source>Pipe intersection: %1, %2 poses round the saddle, the torch turning by at most %3° between neighbours.</source>
        <translation>Rohrverschneidung: %1, %2 Posen um den Sattel, der Brenner dreht sich zwischen Nachbarn um höchstens %3°.</translation>
    </message>
    <message>
        <source>(the planned pipe intersection)</source>
        <translation>(die geplante Rohrverschneidung)</translation>
    </message>
    <message>
        <source>orthogonal</source>
        <translation>orthogonal</translation>
    </message>
    <message>
        <source>oblique</source>
        <translation>schräg</translation>
    </message>
    <message>
        <source>offset</source>
        <translation>versetzt</translation>
    </message>
    <message>
        <source>oblique and offset</source>
        <translation>schräg und versetzt</translation>
    </message>
    <message>
        <source>Kind: %1</source>
        <translation>Art: %1</translation>
    </message>
    <message>
        <source>Main pipe: radius %1 mm (%2 points, %3 mm RMS)</source>
        <translation>Hauptrohr: Radius %1 mm (%2 Punkte, %3 mm RMS)</translation>
    </message>
    <message>
        <source>Branch pipe: radius %1 mm (%2 points, %3 mm RMS)</source>
        <translation>Abzweigrohr: Radius %1 mm (%2 Punkte, %3 mm RMS)</translation>
    </message>
    <message>
        <source>Axis angle: %1°   offset: %2 mm</source>
        <translation>Achswinkel: %1°   Versatz: %2 mm</translation>
    </message>
    <message>
        <source>Seam length: %1 mm</source>
        <translation>Nahtlänge: %1 mm</translation>
    </message>
    <message>
        <source>Seam to the model: %1 mm RMS (seen on %2 % of the curve)</source>
        <translation>Naht zum Modell: %1 mm RMS (auf %2 % der Kurve gesehen)</translation>
    </message>
    <message>
        <source>Poses: %1 (%2 key frames), largest torch step %3°</source>
        <translation>Posen: %1 (%2 Schlüsselposen), größter Brennerschritt %3°</translation>
    </message>
    <message>
        <source>Against the model (seed 001 Eqs. 15-16): position %1 mm RMS, attitude %2 rad RMS, %3 rad max</source>
        <translation>Gegen das Modell (Seed 001 Gl. 15-16): Position %1 mm RMS, Lage %2 rad RMS, %3 rad max</translation>
    </message>
    <message>
        <source>Method: %1</source>
        <translation>Methode: %1</translation>
    </message>
    <message>
        <source>Plan a steel mesh, a pipe intersection or a V-groove from the scan, or open a plan file.</source>
        <translation>Planen Sie eine Stahlmatte, eine Rohrverschneidung oder eine V-Fuge aus dem Scan oder öffnen Sie eine Plandatei.</translation>
    </message>
    <message>
        <source>Groove (V-groove multi-layer)</source>
        <translation>Fuge (V-Fuge, mehrlagig)</translation>
    </message>
    <message>
        <source>Seed 003 values</source>
        <translation type="vanished">Werte aus Seed 003</translation>
    </message>
    <message>
        <source>Seed 003&apos;s values: its method, 13.0 mm² beads at 6.0 mm/s, 3 layers of 1, 2 and 3 beads, torch angle 10°, sections every 2 mm, openings 40-50° and depths 8-12 mm.</source>
        <translation>Die Werte aus Seed 003: sein Verfahren, Raupen von 13,0 mm² bei 6,0 mm/s, 3 Lagen mit 1, 2 und 3 Raupen, Brennerwinkel 10°, Schnitte alle 2 mm, Öffnungen 40-50° und Tiefen 8-12 mm.</translation>
    </message>
    <message>
        <source>Plan a V-groove to see its sections: the profile, the fitted lines, Pt1-Pt4 and the beads.</source>
        <translation>Planen Sie eine V-Fuge, um ihre Schnitte zu sehen: das Profil, die angepassten Geraden, Pt1-Pt4 und die Raupen.</translation>
    </message>
    <message>
        <source>The section shown, along the seam</source>
        <translation>Der angezeigte Schnitt, entlang der Naht</translation>
    </message>
    <message>
        <source>Section:</source>
        <translation>Schnitt:</translation>
    </message>
    <message>
        <source>s (mm)</source>
        <translation>s (mm)</translation>
    </message>
    <message>
        <source>Plan a V-groove to see it along the seam.</source>
        <translation>Planen Sie eine V-Fuge, um den Verlauf entlang der Naht zu sehen.</translation>
    </message>
    <message>
        <source>Top width (Pt1 to Pt4)</source>
        <translation>Breite oben (Pt1 bis Pt4)</translation>
    </message>
    <message>
        <source>width (mm)</source>
        <translation>Breite (mm)</translation>
    </message>
    <message>
        <source>Depth</source>
        <translation>Tiefe</translation>
    </message>
    <message>
        <source>depth (mm)</source>
        <translation>Tiefe (mm)</translation>
    </message>
    <message>
        <source>Section area</source>
        <translation>Schnittfläche</translation>
    </message>
    <message>
        <source>area (mm²)</source>
        <translation>Fläche (mm²)</translation>
    </message>
    <message>
        <source>Planned travel speed</source>
        <translation>Geplanter Vorschub</translation>
    </message>
    <message>
        <source>speed (mm/s)</source>
        <translation>Vorschub (mm/s)</translation>
    </message>
    <message>
        <source>Groove</source>
        <translation>Fuge</translation>
    </message>
    <message>
        <source>Seed 003&apos;s values in the groove planner&apos;s parameters: plan to use them.</source>
        <translation type="vanished">Die Werte aus Seed 003 stehen in den Parametern der Fugenplanung: planen Sie, um sie zu verwenden.</translation>
    </message>
    <message>
        <source>beads&apos; torch paths by layer: %1 … &amp;nbsp; %2 centreline &amp;nbsp; %3 top edges (Pt1, Pt4) &amp;nbsp; torch frames: x red, y green, z blue (towards the work); cone: the torch at each bead&apos;s start</source>
        <translation>Brennerbahnen der Raupen nach Lage: %1 … &amp;nbsp; %2 Mittellinie &amp;nbsp; %3 obere Kanten (Pt1, Pt4) &amp;nbsp; Brennerkoordinatensysteme: x rot, y grün, z blau (zum Werkstück); Kegel: der Brenner am Anfang jeder Raupe</translation>
    </message>
    <message>
        <source>No groove plan: %1 (the plan shown is the previous one)</source>
        <translation>Kein Fugenplan: %1 (der angezeigte Plan ist der vorige)</translation>
    </message>
    <message>
        <source>No groove plan: %1</source>
        <translation>Kein Fugenplan: %1</translation>
    </message>
    <message>
        <source>V-groove: %1 mm along the seam, %2 sections (%3 rejected), %4 beads in %5 layers, %6 poses.</source>
        <translation>V-Fuge: %1 mm entlang der Naht, %2 Schnitte (%3 verworfen), %4 Raupen in %5 Lagen, %6 Posen.</translation>
    </message>
    <message>
        <source>(the planned V-groove)</source>
        <translation>(die geplante V-Fuge)</translation>
    </message>
    <message>
        <source>Beads per layer (root first): %1, %2 beads in %3 layers</source>
        <translation>Raupen je Lage (Wurzel zuerst): %1, %2 Raupen in %3 Lagen</translation>
    </message>
    <message>
        <source>Poses: %1 (%2 a bead, one a section)</source>
        <translation>Posen: %1 (%2 je Raupe, eine je Schnitt)</translation>
    </message>
    <message>
        <source>Sections: %1 over %2 mm, %3 rejected (filled from their neighbours)</source>
        <translation>Schnitte: %1 über %2 mm, %3 verworfen (aus den Nachbarn ergänzt)</translation>
    </message>
    <message>
        <source>Section area: %1-%2 mm²; travel speed %3-%4 mm/s</source>
        <translation>Schnittfläche: %1-%2 mm²; Vorschub %3-%4 mm/s</translation>
    </message>
    <message>
        <source>Method: %1 (%2 groove points)</source>
        <translation>Verfahren: %1 (%2 Fugenpunkte)</translation>
    </message>
    <message>
        <source>Warnings: none</source>
        <translation>Warnungen: keine</translation>
    </message>
    <message>
        <source>Warnings: %1</source>
        <translation type="vanished">Warnungen: %1</translation>
    </message>
    <message>
        <source>section %1 of %2, s = %3 mm, area %4 mm², %5 beads</source>
        <translation>Schnitt %1 von %2, s = %3 mm, Fläche %4 mm², %5 Raupen</translation>
    </message>
    <message>
        <source> (rejected: %1)</source>
        <translation> (verworfen: %1)</translation>
    </message>
    <message>
        <source>Warnings: %1 (listed under the view)</source>
        <translation>Warnungen: %1 (unter der Ansicht aufgeführt)</translation>
    </message>
    <message>
        <source>x,y,z points along the seam (CSV)</source>
        <translation>x,y,z-Punkte entlang der Naht (CSV)</translation>
    </message>
    <message>
        <source>The observed seam: its points in order along it, in mm in the camera frame of the scan.</source>
        <translation>Die beobachtete Naht: ihre Punkte der Reihe nach entlang der Naht, in mm im Kamerakoordinatensystem des Scans.</translation>
    </message>
    <message>
        <source>a JSON library or a folder of them</source>
        <translation>eine JSON-Bibliothek oder ein Ordner davon</translation>
    </message>
    <message>
        <source>File…</source>
        <translation>Datei…</translation>
    </message>
    <message>
        <source>Folder…</source>
        <translation>Ordner…</translation>
    </message>
    <message>
        <source>The CAD model seams: a JSON library file, or a folder whose JSON files are read.</source>
        <translation>Die CAD-Modellnähte: eine JSON-Bibliotheksdatei oder ein Ordner, dessen JSON-Dateien gelesen werden.</translation>
    </message>
    <message>
        <source>Observed seam:</source>
        <translation>Beobachtete Naht:</translation>
    </message>
    <message>
        <source>Model library:</source>
        <translation>Modellbibliothek:</translation>
    </message>
    <message>
        <source>Observed point&apos;s distance to the chosen model</source>
        <translation>Abstand des beobachteten Punkts zum gewählten Modell</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>Modell</translation>
    </message>
    <message>
        <source>Score (mm²)</source>
        <translation>Bewertung (mm²)</translation>
    </message>
    <message>
        <source>RMS (mm)</source>
        <translation>RMS (mm)</translation>
    </message>
    <message>
        <source>Inliers (%)</source>
        <translation>Inlier (%)</translation>
    </message>
    <message>
        <source>Coverage (%)</source>
        <translation>Abdeckung (%)</translation>
    </message>
    <message>
        <source>Refined</source>
        <translation>Verfeinert</translation>
    </message>
    <message>
        <source>Every model of the library where it fits best: the lowest score (the mean squared distance, misses counted at the inlier distance) is chosen. Refined: placed on every observed point; no: far from the best, placed on a subsample only.</source>
        <translation>Jedes Modell der Bibliothek dort, wo es am besten passt: die niedrigste Bewertung (der mittlere quadratische Abstand, Fehltreffer mit dem Inlier-Abstand gezählt) wird gewählt. Verfeinert: auf allen beobachteten Punkten platziert; nein: weit vom besten entfernt, nur auf einer Stichprobe platziert.</translation>
    </message>
    <message>
        <source>Match to CAD</source>
        <translation>Abgleich mit CAD</translation>
    </message>
    <message>
        <source>observed points coloured by their distance to the chosen model (bar above) &amp;nbsp; %1 the chosen model moved onto them &amp;nbsp; %2 path &amp;nbsp; %3 the other models, each where it fits best &amp;nbsp; torch frames: x red, y green, z blue (towards the work); cone: the torch at the start</source>
        <translation>beobachtete Punkte nach ihrem Abstand zum gewählten Modell gefärbt (Balken oben) &amp;nbsp; %1 das gewählte Modell auf sie gelegt &amp;nbsp; %2 Bahn &amp;nbsp; %3 die anderen Modelle, jedes dort, wo es am besten passt &amp;nbsp; Brennerkoordinatensysteme: x rot, y grün, z blau (zum Werkstück); Kegel: der Brenner am Start</translation>
    </message>
    <message>
        <source>Match</source>
        <translation>Abgleichen</translation>
    </message>
    <message>
        <source>No match: %1 (the result shown is the previous one)</source>
        <translation>Kein Abgleich: %1 (das gezeigte Ergebnis ist das vorige)</translation>
    </message>
    <message>
        <source>No match: %1</source>
        <translation>Kein Abgleich: %1</translation>
    </message>
    <message>
        <source>Matched to %1: score %2 mm², %3 mm RMS, %4 of %5 observed points within the inlier distance; the model&apos;s path of %6 poses moved onto the part.</source>
        <translation>Zugeordnet zu %1: Bewertung %2 mm², %3 mm RMS, %4 von %5 beobachteten Punkten innerhalb des Inlier-Abstands; die Bahn des Modells mit %6 Posen auf das Bauteil gelegt.</translation>
    </message>
    <message>
        <source>(the path of %1 matched to the observed seam)</source>
        <translation>(die Bahn von %1, der beobachteten Naht zugeordnet)</translation>
    </message>
    <message>
        <source>Open an observed seam</source>
        <translation>Beobachtete Naht öffnen</translation>
    </message>
    <message>
        <source>Points (*.csv *.txt);;All files (*)</source>
        <translation>Punkte (*.csv *.txt);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Choose a folder of model seams</source>
        <translation>Ordner mit Modellnähten wählen</translation>
    </message>
    <message>
        <source>Open a model library</source>
        <translation>Modellbibliothek öffnen</translation>
    </message>
    <message>
        <source>Libraries (*.json);;All files (*)</source>
        <translation>Bibliotheken (*.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Choose the observed seam (CSV) and the model library (a JSON file or a folder).</source>
        <translation>Wählen Sie die beobachtete Naht (CSV) und die Modellbibliothek (eine JSON-Datei oder einen Ordner).</translation>
    </message>
    <message>
        <source>Matching…</source>
        <translation>Abgleich läuft…</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>ja</translation>
    </message>
    <message>
        <source>no (subsample)</source>
        <translation>nein (Stichprobe)</translation>
    </message>
    <message>
        <source>Model: %1</source>
        <translation>Modell: %1</translation>
    </message>
    <message>
        <source>Score: %1 mm² (the mean squared distance, misses counted at the inlier distance)</source>
        <translation>Bewertung: %1 mm² (der mittlere quadratische Abstand, Fehltreffer mit dem Inlier-Abstand gezählt)</translation>
    </message>
    <message>
        <source>Inliers: %1 of %2 observed points (%3 %), %4 mm RMS; %5 outliers removed before matching</source>
        <translation>Inlier: %1 von %2 beobachteten Punkten (%3 %), %4 mm RMS; %5 Ausreißer vor dem Abgleich entfernt</translation>
    </message>
    <message>
        <source>Seen: %1 % of the model&apos;s length</source>
        <translation>Gesehen: %1 % der Länge des Modells</translation>
    </message>
    <message>
        <source>The part (observed_T_model): moved by %1 mm, turned %2° about %3</source>
        <translation>Das Bauteil (observed_T_model): um %1 mm verschoben, um %2° um %3 gedreht</translation>
    </message>
    <message>
        <source>Path: %1 poses of the model&apos;s, in the observed frame</source>
        <translation>Bahn: %1 Posen des Modells, im Koordinatensystem der Beobachtung</translation>
    </message>
    <message>
        <source>Method: %1, %2 iterations, %3 ms</source>
        <translation>Methode: %1, %2 Iterationen, %3 ms</translation>
    </message>
    <message>
        <source>mm</source>
        <translation>mm</translation>
    </message>
    <message>
        <source>Match to CAD (observed seam to model seams)</source>
        <translation>Abgleich mit CAD (beobachtete Naht zu Modellnähten)</translation>
    </message>
    <message>
        <source>Li et al. 2025 values</source>
        <translation>Werte aus Li et al. 2025</translation>
    </message>
    <message>
        <source>Li et al. 2025&apos;s values in the groove planner&apos;s parameters: plan to use them.</source>
        <translation>Die Werte aus Li et al. 2025 stehen in den Parametern der Fugenplanung: planen Sie, um sie zu verwenden.</translation>
    </message>
    <message>
        <source>The pipe-intersection planner will use the seam found in %1 (%2 points) as the observed seam: Plan runs it.</source>
        <translation>Der Rohrverschneidungs-Planer verwendet die in %1 gefundene Naht (%2 Punkte) als beobachtete Naht: Planen startet ihn.</translation>
    </message>
</context>
<context>
    <name>wb::ProductionPage</name>
    <message>
        <source>Database:</source>
        <translation>Datenbank:</translation>
    </message>
    <message>
        <source>an SQLite file (records.sqlite) or postgresql://user@host/db</source>
        <translation>eine SQLite-Datei (records.sqlite) oder postgresql://user@host/db</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Durchsuchen…</translation>
    </message>
    <message>
        <source>Open a results database</source>
        <translation>Ergebnisdatenbank öffnen</translation>
    </message>
    <message>
        <source>SQLite databases (*.sqlite *.db);;All files (*)</source>
        <translation>SQLite-Datenbanken (*.sqlite *.db);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>Öffnen</translation>
    </message>
    <message>
        <source>Part type:</source>
        <translation>Teiletyp:</translation>
    </message>
    <message>
        <source>Quantity:</source>
        <translation>Größe:</translation>
    </message>
    <message>
        <source>Station:</source>
        <translation>Station:</translation>
    </message>
    <message>
        <source>Verdict:</source>
        <translation>Urteil:</translation>
    </message>
    <message>
        <source>All</source>
        <translation>Alle</translation>
    </message>
    <message>
        <source>Passed</source>
        <translation>Bestanden</translation>
    </message>
    <message>
        <source>Failed</source>
        <translation>Nicht bestanden</translation>
    </message>
    <message>
        <source>Measured, not graded</source>
        <translation>Gemessen, nicht bewertet</translation>
    </message>
    <message>
        <source>From</source>
        <translation>Von</translation>
    </message>
    <message>
        <source>to</source>
        <translation>bis</translation>
    </message>
    <message>
        <source>Chart</source>
        <translation>Karte</translation>
    </message>
    <message>
        <source>Specification from the standard</source>
        <translation>Spezifikation aus der Norm</translation>
    </message>
    <message>
        <source>Export CSV…</source>
        <translation>CSV exportieren…</translation>
    </message>
    <message>
        <source>Export the chart&apos;s points</source>
        <translation>Punkte der Karte exportieren</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <source>Open a results database and choose what to chart</source>
        <translation>Ergebnisdatenbank öffnen und wählen, was dargestellt wird</translation>
    </message>
    <message>
        <source>Give a database: an SQLite file or a postgresql:// connection string.</source>
        <translation>Geben Sie eine Datenbank an: eine SQLite-Datei oder eine postgresql://-Verbindung.</translation>
    </message>
    <message>
        <source>%1: no such results database</source>
        <translation>%1: keine solche Ergebnisdatenbank</translation>
    </message>
    <message>
        <source>%1: part types %2</source>
        <translation>%1: Teiletypen %2</translation>
    </message>
    <message>
        <source>%1 holds no inspections yet</source>
        <translation>%1 enthält noch keine Prüfungen</translation>
    </message>
    <message>
        <source>All stations</source>
        <translation>Alle Stationen</translation>
    </message>
    <message>
        <source>Open a results database and choose a part type and a quantity.</source>
        <translation>Ergebnisdatenbank öffnen und einen Teiletyp und eine Größe wählen.</translation>
    </message>
    <message>
        <source>A chart parameter is not valid: see the red field.</source>
        <translation>Ein Kartenparameter ist ungültig: siehe das rote Feld.</translation>
    </message>
    <message>
        <source>no recorded values of %1 for part type %2 with these filters</source>
        <translation>keine aufgezeichneten Werte von %1 für Teiletyp %2 mit diesen Filtern</translation>
    </message>
    <message>
        <source>Reading the records…</source>
        <translation>Daten werden gelesen…</translation>
    </message>
    <message>
        <source>Charting</source>
        <translation>Darstellen</translation>
    </message>
    <message>
        <source>part %1, %2, %3</source>
        <translation>Teil %1, %2, %3</translation>
    </message>
    <message>
        <source>%1: subgroup means (X-bar)</source>
        <translation>%1: Untergruppenmittel (X-quer)</translation>
    </message>
    <message>
        <source>%1: individuals</source>
        <translation>%1: Einzelwerte</translation>
    </message>
    <message>
        <source>inspections in time order; the baseline shaded</source>
        <translation>Prüfungen in zeitlicher Reihenfolge; die Basis schattiert</translation>
    </message>
    <message>
        <source>%1: subgroup ranges (R)</source>
        <translation>%1: Untergruppenspannweiten (R)</translation>
    </message>
    <message>
        <source>%1: moving range</source>
        <translation>%1: gleitende Spannweite</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1 points&lt;/b&gt; from %2</source>
        <translation>&lt;b&gt;%1 Punkte&lt;/b&gt; aus %2</translation>
    </message>
    <message>
        <source>Centre %1, control limits %2 … %3, sigma within %4</source>
        <translation>Mitte %1, Eingriffsgrenzen %2 … %3, Sigma innerhalb %4</translation>
    </message>
    <message>
        <source>Baseline: points %1 to %2</source>
        <translation>Basis: Punkte %1 bis %2</translation>
    </message>
    <message>
        <source>Specification %1 … %2: Cp %3, Cpk %4, Pp %5, Ppk %6</source>
        <translation>Spezifikation %1 … %2: Cp %3, Cpk %4, Pp %5, Ppk %6</translation>
    </message>
    <message>
        <source>No specification limit: give one, or choose a standard and its nominal.</source>
        <translation>Keine Spezifikationsgrenze: geben Sie eine an oder wählen Sie eine Norm und ihr Nennmaß.</translation>
    </message>
    <message>
        <source>No run rule is broken: the process is in control.</source>
        <translation>Keine Regel verletzt: Der Prozess ist unter Kontrolle.</translation>
    </message>
    <message>
        <source>Out of control:</source>
        <translation>Außer Kontrolle:</translation>
    </message>
    <message>
        <source>%1 (%2): first at point %3 (part %4), points flagged %5</source>
        <translation>%1 (%2): zuerst bei Punkt %3 (Teil %4), markierte Punkte %5</translation>
    </message>
    <message>
        <source>Charted %1 of %2.</source>
        <translation>%1 von %2 dargestellt.</translation>
    </message>
    <message>
        <source>Part %1 (%2) has no report file to open.</source>
        <translation>Teil %1 (%2) hat keine Berichtsdatei zum Öffnen.</translation>
    </message>
    <message>
        <source>Opening the report of part %1.</source>
        <translation>Bericht von Teil %1 wird geöffnet.</translation>
    </message>
    <message>
        <source>Wrote %1.</source>
        <translation>%1 geschrieben.</translation>
    </message>
    <message>
        <source>Production records</source>
        <translation>Produktionsdaten</translation>
    </message>
</context>
<context>
    <name>wb::ResidualChart</name>
    <message>
        <source>Translation residual per pose (mm); outliers in red</source>
        <translation>Translationsresiduum pro Pose (mm); Ausreißer in Rot</translation>
    </message>
</context>
<context>
    <name>wb::SeamPage</name>
    <message>
        <source>Choose a frame (image, organised cloud and intrinsics), the region of interest and the parameters, then find the seam.</source>
        <translation>Wählen Sie einen Frame (Bild, organisierte Punktwolke und Intrinsik), den interessierenden Bereich und die Parameter, dann suchen Sie die Naht.</translation>
    </message>
    <message>
        <source>Frame and region of interest</source>
        <translation>Frame und interessierender Bereich</translation>
    </message>
    <message>
        <source>The camera image the edges are found in. PREFIX.pcd and PREFIX.yaml beside PREFIX.png are proposed as its frame.</source>
        <translation>Das Kamerabild, in dem die Kanten gesucht werden. PREFIX.pcd und PREFIX.yaml neben PREFIX.png werden als sein Frame vorgeschlagen.</translation>
    </message>
    <message>
        <source>organised cloud (.pcd) or depth image</source>
        <translation>organisierte Punktwolke (.pcd) oder Tiefenbild</translation>
    </message>
    <message>
        <source>The frame&apos;s organised point map (the image&apos;s size) or its depth image: each chain pixel is lifted to 3-D through it.</source>
        <translation>Die organisierte Punktkarte des Frames (in Bildgröße) oder sein Tiefenbild: jedes Kettenpixel wird über sie in 3-D gehoben.</translation>
    </message>
    <message>
        <source>the camera&apos;s YAML</source>
        <translation>die YAML-Datei der Kamera</translation>
    </message>
    <message>
        <source>The camera matrix that back-projects the seam points to the camera frame (mm).</source>
        <translation>Die Kameramatrix, die die Nahtpunkte ins Kamerakoordinatensystem (mm) zurückprojiziert.</translation>
    </message>
    <message>
        <source>The rectifiable pair&apos;s left image; the right image and stereo.yaml beside it are proposed. The region of interest is in this image.</source>
        <translation>Das linke Bild des rektifizierbaren Paars; das rechte Bild und stereo.yaml daneben werden vorgeschlagen. Der interessierende Bereich liegt in diesem Bild.</translation>
    </message>
    <message>
        <source>the right camera&apos;s image</source>
        <translation>das Bild der rechten Kamera</translation>
    </message>
    <message>
        <source>The pair&apos;s right image, of the left image&apos;s size.</source>
        <translation>Das rechte Bild des Paars, in der Größe des linken.</translation>
    </message>
    <message>
        <source>stereo.yaml (K1 D1 K2 D2 R T)</source>
        <translation>stereo.yaml (K1 D1 K2 D2 R T)</translation>
    </message>
    <message>
        <source>The pair&apos;s calibration as cv::stereoCalibrate writes it (T in mm).</source>
        <translation>Die Kalibrierung des Paars, wie cv::stereoCalibrate sie schreibt (T in mm).</translation>
    </message>
    <message>
        <source>One frame: image and organised cloud (mono + depth)</source>
        <translation>Ein Frame: Bild und organisierte Punktwolke (Mono + Tiefe)</translation>
    </message>
    <message>
        <source>Stereo pair: left and right images</source>
        <translation>Stereopaar: linkes und rechtes Bild</translation>
    </message>
    <message>
        <source>One frame: each chain pixel lifted through the organised cloud (seed 001; methods default and paper001). A stereo pair: the chains matched along the rectified rows and triangulated (seed 004; methods default and paper004).</source>
        <translation>Ein Frame: jedes Kettenpixel über die organisierte Punktwolke gehoben (Seed 001; Methoden default und paper001). Ein Stereopaar: die Ketten entlang der rektifizierten Zeilen zugeordnet und trianguliert (Seed 004; Methoden default und paper004).</translation>
    </message>
    <message>
        <source>Seam from:</source>
        <translation>Naht aus:</translation>
    </message>
    <message>
        <source>Whole image</source>
        <translation>Ganzes Bild</translation>
    </message>
    <message>
        <source>Rectangle drawn on the image</source>
        <translation>Im Bild gezeichnetes Rechteck</translation>
    </message>
    <message>
        <source>Grey-level rule (dark region, τ = 80)</source>
        <translation>Grauwertregel (dunkler Bereich, τ = 80)</translation>
    </message>
    <message>
        <source>Where the seam is searched: the whole image; a rectangle drawn with the mouse (Draw, then drag over the image); or seed 004&apos;s grey-level rule: the image binarised below 80, the dark region spanning the longest distance, its box and 10 px round it.</source>
        <translation>Wo die Naht gesucht wird: im ganzen Bild; in einem mit der Maus gezeichneten Rechteck (Zeichnen, dann über das Bild ziehen); oder nach der Grauwertregel von Seed 004: das Bild unter 80 binarisiert, der dunkle Bereich mit der größten Ausdehnung, sein umschließendes Rechteck und 10 px darum.</translation>
    </message>
    <message>
        <source>Draw</source>
        <translation>Zeichnen</translation>
    </message>
    <message>
        <source>Drag over the image to draw the region of interest; the view pans again afterwards.</source>
        <translation>Ziehen Sie über das Bild, um den interessierenden Bereich zu zeichnen; danach verschiebt die Ansicht wieder.</translation>
    </message>
    <message>
        <source>Region:</source>
        <translation>Bereich:</translation>
    </message>
    <message>
        <source>High exposure:</source>
        <translation>Hohe Belichtung:</translation>
    </message>
    <message>
        <source>optional: the image at high exposure, for the grey rule</source>
        <translation>optional: das Bild bei hoher Belichtung, für die Grauwertregel</translation>
    </message>
    <message>
        <source>With the grey-level rule: the same view taken at high exposure, where the plates saturate and the seam stays dark; the rule is applied to it instead of the frame&apos;s image (the CLI&apos;s --roi-image).</source>
        <translation>Mit der Grauwertregel: dieselbe Ansicht bei hoher Belichtung aufgenommen, in der die Bleche sättigen und die Naht dunkel bleibt; die Regel wird auf sie statt auf das Bild des Frames angewandt (--roi-image der CLI).</translation>
    </message>
    <message>
        <source>Open the image taken at high exposure</source>
        <translation>Bild bei hoher Belichtung öffnen</translation>
    </message>
    <message>
        <source>Images (*.png *.tif *.tiff *.jpg *.jpeg *.bmp);;All files (*)</source>
        <translation>Bilder (*.png *.tif *.tiff *.jpg *.jpeg *.bmp);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Find the seam</source>
        <translation>Naht finden</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Seam</source>
        <translation>Naht</translation>
    </message>
    <message>
        <source>No seam yet.</source>
        <translation>Noch keine Naht.</translation>
    </message>
    <message>
        <source>Save seam…</source>
        <translation>Naht speichern…</translation>
    </message>
    <message>
        <source>Writes the seam&apos;s points, 1 point per output spacing along the curve, as CSV x,y,z (mm, camera frame), as weldbench-cli seam -o does.</source>
        <translation>Schreibt die Punkte der Naht, ein Punkt je Ausgabeabstand entlang der Kurve, als CSV x,y,z (mm, Kamerakoordinaten), wie weldbench-cli seam -o.</translation>
    </message>
    <message>
        <source>Make plan…</source>
        <translation>Plan erstellen…</translation>
    </message>
    <message>
        <source>Opens the planning page&apos;s pipe-intersection planner on the frame&apos;s cloud with this seam as the observed seam (weldbench-cli saddle SCAN --seam SEAM.csv).</source>
        <translation>Öffnet den Rohrverschneidungs-Planer der Planungsseite auf der Punktwolke des Frames mit dieser Naht als beobachteter Naht (weldbench-cli saddle SCAN --seam SEAM.csv).</translation>
    </message>
    <message>
        <source>Choose a frame to see its image with the edges and chains found in it.</source>
        <translation>Wählen Sie einen Frame, um sein Bild mit den darin gefundenen Kanten und Ketten zu sehen.</translation>
    </message>
    <message>
        <source>The fitted points&apos; distances to the B-spline appear here.</source>
        <translation>Hier erscheinen die Abstände der angepassten Punkte zum B-Spline.</translation>
    </message>
    <message>
        <source>Finding the seam… %1</source>
        <translation>Suche die Naht… %1</translation>
    </message>
    <message>
        <source>%1 edge pixels &amp;nbsp; chains: a colour each (the seam&apos;s after a run), %2 rejected (dashed; hover for the reason) &amp;nbsp; %3 region of interest &amp;nbsp; wheel: zoom, drag: pan, double click: fit</source>
        <translation>%1 Kantenpixel &amp;nbsp; Ketten: je eine Farbe (nach einem Lauf die der Naht), %2 verworfen (gestrichelt; Grund beim Überfahren) &amp;nbsp; %3 interessierender Bereich &amp;nbsp; Rad: Zoom, Ziehen: Verschieben, Doppelklick: Einpassen</translation>
    </message>
    <message>
        <source>the frame&apos;s points (%1 in the region of interest); %2 lifted seam points; %3 the B-spline (camera frame, mm)</source>
        <translation>die Punkte des Frames (%1 im interessierenden Bereich); %2 gehobene Nahtpunkte; %3 der B-Spline (Kamerakoordinaten, mm)</translation>
    </message>
    <message>
        <source>Fitted points&apos; distance to the B-spline</source>
        <translation>Abstand der angepassten Punkte zum B-Spline</translation>
    </message>
    <message>
        <source>along the seam (mm)</source>
        <translation>entlang der Naht (mm)</translation>
    </message>
    <message>
        <source>residual (mm)</source>
        <translation>Residuum (mm)</translation>
    </message>
    <message>
        <source>Draw a rectangle on the image (Draw, then drag).</source>
        <translation>Zeichnen Sie ein Rechteck ins Bild (Zeichnen, dann ziehen).</translation>
    </message>
    <message>
        <source>No dark region: %1</source>
        <translation>Kein dunkler Bereich: %1</translation>
    </message>
    <message>
        <source>The whole image.</source>
        <translation>Das ganze Bild.</translation>
    </message>
    <message>
        <source>x %1, y %2, %3 × %4 px</source>
        <translation>x %1, y %2, %3 × %4 px</translation>
    </message>
    <message>
        <source>Draw the region of interest on the image first (Draw, then drag), or choose the whole image.</source>
        <translation>Zeichnen Sie zuerst den interessierenden Bereich ins Bild (Zeichnen, dann ziehen) oder wählen Sie das ganze Bild.</translation>
    </message>
    <message>
        <source>The region of interest x %1, y %2, %3 × %4 px is not inside the %5 × %6 image; nothing was changed.</source>
        <translation>Der interessierende Bereich x %1, y %2, %3 × %4 px liegt nicht im %5 × %6-Bild; nichts wurde geändert.</translation>
    </message>
    <message>
        <source>chain %1: %2 px, not yet tested against the depth map (Find the seam)</source>
        <translation>Kette %1: %2 px, noch nicht an der Tiefenkarte geprüft (Naht finden)</translation>
    </message>
    <message>
        <source>is %1 but %2 is %3</source>
        <translation>ist %1, aber %2 ist %3</translation>
    </message>
    <message>
        <source>Edges</source>
        <translation>Kanten</translation>
    </message>
    <message>
        <source>No dark region for the grey-level rule: %1</source>
        <translation>Kein dunkler Bereich für die Grauwertregel: %1</translation>
    </message>
    <message>
        <source>Preview: %1 edge pixels, %2 chains of at least the shortest chain&apos;s length; edges %3 ms, chains %4 ms</source>
        <translation>Vorschau: %1 Kantenpixel, %2 Ketten von mindestens der kürzesten Kettenlänge; Kanten %3 ms, Ketten %4 ms</translation>
    </message>
    <message>
        <source>The seam needs the frame&apos;s image, its organised cloud (or depth image) and its intrinsics.</source>
        <translation>Die Naht braucht das Bild des Frames, seine organisierte Punktwolke (oder sein Tiefenbild) und seine Intrinsik.</translation>
    </message>
    <message>
        <source>deepest pixel of the depth profile (paper001)</source>
        <translation>tiefstes Pixel des Tiefenprofils (paper001)</translation>
    </message>
    <message>
        <source>two lines fitted to the depth profile (default)</source>
        <translation>zwei an das Tiefenprofil angepasste Geraden (default)</translation>
    </message>
    <message>
        <source>reading the frame</source>
        <translation>Frame lesen</translation>
    </message>
    <message>
        <source>the seam</source>
        <translation>die Naht</translation>
    </message>
    <message>
        <source>the 3-D view</source>
        <translation>die 3-D-Ansicht</translation>
    </message>
    <message>
        <source>the region of interest x %1, y %2, %3 × %4 px is not inside the %5 × %6 image</source>
        <translation>der interessierende Bereich x %1, y %2, %3 × %4 px liegt nicht im %5 × %6-Bild</translation>
    </message>
    <message>
        <source>Finding the seam…</source>
        <translation>Suche die Naht…</translation>
    </message>
    <message>
        <source>The stereo seam needs the left image, the right image and the pair&apos;s calibration.</source>
        <translation>Die Stereonaht braucht das linke Bild, das rechte Bild und die Kalibrierung des Paars.</translation>
    </message>
    <message>
        <source>seed 004&apos;s matching rules, the edge pixel triangulated (paper004)</source>
        <translation>die Zuordnungsregeln von Seed 004, das Kantenpixel trianguliert (paper004)</translation>
    </message>
    <message>
        <source>matches along the chain&apos;s median disparity, the dark line&apos;s centre triangulated (default)</source>
        <translation>Zuordnungen am Median der Disparität entlang der Kette, die Mitte der dunklen Linie trianguliert (default)</translation>
    </message>
    <message>
        <source>reading the pair</source>
        <translation>Paar lesen</translation>
    </message>
    <message>
        <source>Cancelled; the shown seam is unchanged.</source>
        <translation>Abgebrochen; die angezeigte Naht bleibt unverändert.</translation>
    </message>
    <message>
        <source>%1 (the shown seam is unchanged)</source>
        <translation>%1 (die angezeigte Naht bleibt unverändert)</translation>
    </message>
    <message>
        <source>rejected: only %1 of its %2 pixels (%3 %) lie on a groove of the depth map; a seam chain needs %4 %</source>
        <translation>verworfen: nur %1 seiner %2 Pixel (%3 %) liegen auf einer Rinne der Tiefenkarte; eine Nahtkette braucht %4 %</translation>
    </message>
    <message>
        <source>seam chain %1: %2 px beside the dark line, matched in the right image</source>
        <translation>Nahtkette %1: %2 px neben der dunklen Linie, im rechten Bild zugeordnet</translation>
    </message>
    <message>
        <source>seam chain %1: %2 px, lifted to 3-D</source>
        <translation>Nahtkette %1: %2 px, in 3-D gehoben</translation>
    </message>
    <message>
        <source>Found the seam in %1.</source>
        <translation>Naht in %1 gefunden.</translation>
    </message>
    <message>
        <source>Method: %1</source>
        <translation>Methode: %1</translation>
    </message>
    <message>
        <source>Region: the whole image</source>
        <translation>Bereich: das ganze Bild</translation>
    </message>
    <message>
        <source>Region: x %1, y %2, %3 × %4 px</source>
        <translation>Bereich: x %1, y %2, %3 × %4 px</translation>
    </message>
    <message>
        <source>Seam chains: %1 of %2 chains in the region (%3 rejected)</source>
        <translation>Nahtketten: %1 von %2 Ketten im Bereich (%3 verworfen)</translation>
    </message>
    <message>
        <source>Matches: %1 of %2 chain pixels (disparities %3-%4 px); %5 triangulated, %6 dropped by the filters; %7 fitted</source>
        <translation>Zuordnungen: %1 von %2 Kettenpixeln (Disparitäten %3-%4 px); %5 trianguliert, %6 von den Filtern verworfen; %7 angepasst</translation>
    </message>
    <message>
        <source>Lifted points: %1 (%2 interpolated along a chain), %3 dropped by the filters; %4 fitted</source>
        <translation>Gehobene Punkte: %1 (%2 entlang einer Kette interpoliert), %3 von den Filtern verworfen; %4 angepasst</translation>
    </message>
    <message>
        <source>Fit RMS: %1 mm, largest %2 mm (%3 control points, degree %4)</source>
        <translation>Anpassung RMS: %1 mm, größter %2 mm (%3 Kontrollpunkte, Grad %4)</translation>
    </message>
    <message>
        <source>Length: %1 mm, %2 output points</source>
        <translation>Länge: %1 mm, %2 Ausgabepunkte</translation>
    </message>
    <message>
        <source>Time: %1 ms (%2)</source>
        <translation>Zeit: %1 ms (%2)</translation>
    </message>
    <message>
        <source>Save the seam</source>
        <translation>Naht speichern</translation>
    </message>
    <message>
        <source>Seam points (*.csv);;All files (*)</source>
        <translation>Nahtpunkte (*.csv);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Saved %1 seam points to %2.</source>
        <translation>%1 Nahtpunkte in %2 gespeichert.</translation>
    </message>
</context>
<context>
    <name>wb::SegmentPage</name>
    <message>
        <source>Choose an image (with its frame&apos;s cloud and intrinsics for the 3-D seam) and run the network.</source>
        <translation>Wählen Sie ein Bild (mit Punktwolke und Intrinsik seines Frames für die 3-D-Naht) und starten Sie das Netz.</translation>
    </message>
    <message>
        <source>Image and network</source>
        <translation>Bild und Netz</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation type="vanished">Durchsuchen…</translation>
    </message>
    <message>
        <source>Images (*.png *.tif *.tiff *.jpg *.jpeg *.bmp);;All files (*)</source>
        <translation type="vanished">Bilder (*.png *.tif *.tiff *.jpg *.jpeg *.bmp);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Image:</source>
        <translation type="vanished">Bild:</translation>
    </message>
    <message>
        <source>grey or colour image, 8- or 16-bit</source>
        <translation type="vanished">Grau- oder Farbbild, 8 oder 16 Bit</translation>
    </message>
    <message>
        <source>The camera image the network looks at. PREFIX.pcd and PREFIX.yaml beside PREFIX.png are proposed as its frame.</source>
        <translation>Das Kamerabild, das das Netz betrachtet. PREFIX.pcd und PREFIX.yaml neben PREFIX.png werden als sein Frame vorgeschlagen.</translation>
    </message>
    <message>
        <source>Open an image</source>
        <translation type="vanished">Bild öffnen</translation>
    </message>
    <message>
        <source>Cloud or depth:</source>
        <translation type="vanished">Wolke oder Tiefe:</translation>
    </message>
    <message>
        <source>optional: organised cloud (.pcd) or depth image</source>
        <translation>optional: organisierte Punktwolke (.pcd) oder Tiefenbild</translation>
    </message>
    <message>
        <source>The frame&apos;s organised point map (the image&apos;s size) or its depth image: the seam&apos;s samples take their depth from it.</source>
        <translation>Die organisierte Punktkarte des Frames (in Bildgröße) oder sein Tiefenbild: die Stützpunkte der Naht nehmen ihre Tiefe daraus.</translation>
    </message>
    <message>
        <source>Open the frame&apos;s cloud or depth image</source>
        <translation type="vanished">Punktwolke oder Tiefenbild des Frames öffnen</translation>
    </message>
    <message>
        <source>Organised clouds and depth images (*.pcd *.png *.tif *.tiff);;All files (*)</source>
        <translation type="vanished">Organisierte Punktwolken und Tiefenbilder (*.pcd *.png *.tif *.tiff);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Intrinsics:</source>
        <translation type="vanished">Intrinsik:</translation>
    </message>
    <message>
        <source>optional: the camera&apos;s YAML</source>
        <translation>optional: die YAML-Datei der Kamera</translation>
    </message>
    <message>
        <source>The camera matrix that back-projects the samples to the camera frame (mm).</source>
        <translation>Die Kameramatrix, die die Stützpunkte ins Kamerakoordinatensystem zurückprojiziert (mm).</translation>
    </message>
    <message>
        <source>Open the camera intrinsics</source>
        <translation type="vanished">Kamera-Intrinsik öffnen</translation>
    </message>
    <message>
        <source>Intrinsics (*.yaml *.yml *.xml *.json);;All files (*)</source>
        <translation type="vanished">Intrinsik (*.yaml *.yml *.xml *.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Network:</source>
        <translation>Netz:</translation>
    </message>
    <message>
        <source>the shipped network</source>
        <translation>das mitgelieferte Netz</translation>
    </message>
    <message>
        <source>An ONNX network of the same form as the shipped one; empty: the shipped network.</source>
        <translation>Ein ONNX-Netz derselben Form wie das mitgelieferte; leer: das mitgelieferte Netz.</translation>
    </message>
    <message>
        <source>Open an ONNX network</source>
        <translation>ONNX-Netz öffnen</translation>
    </message>
    <message>
        <source>ONNX networks (*.onnx);;All files (*)</source>
        <translation>ONNX-Netze (*.onnx);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Find the weld</source>
        <translation>Naht finden</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>Ergebnis</translation>
    </message>
    <message>
        <source>No result yet.</source>
        <translation>Noch kein Ergebnis.</translation>
    </message>
    <message>
        <source>Run the network to see the image with the weld it finds.</source>
        <translation>Starten Sie das Netz, um das Bild mit der gefundenen Naht zu sehen.</translation>
    </message>
    <message>
        <source>%1 weld mask &amp;nbsp; %2 skeleton samples &amp;nbsp; %3 region of interest (dashed) &amp;nbsp; wheel: zoom, drag: pan, double click: fit</source>
        <translation>%1 Nahtmaske &amp;nbsp; %2 Skelett-Stützpunkte &amp;nbsp; %3 interessierender Bereich (gestrichelt) &amp;nbsp; Mausrad: Zoom, Ziehen: Verschieben, Doppelklick: Einpassen</translation>
    </message>
    <message>
        <source>the frame&apos;s points: %1 in the mask, %2 in the region of interest; %3 the seam&apos;s 3-D samples (camera frame, mm)</source>
        <translation>die Punkte des Frames: %1 in der Maske, %2 im interessierenden Bereich; %3 die 3-D-Stützpunkte der Naht (Kamerakoordinatensystem, mm)</translation>
    </message>
    <message>
        <source>Finding the weld… %1</source>
        <translation>Suche die Naht… %1</translation>
    </message>
    <message>
        <source>The cloud (or depth image) and the intrinsics go together: give both or neither.</source>
        <translation>Punktwolke (oder Tiefenbild) und Intrinsik gehören zusammen: geben Sie beide an oder keines.</translation>
    </message>
    <message>
        <source>reading the image</source>
        <translation>Bild lesen</translation>
    </message>
    <message>
        <source>the network</source>
        <translation>das Netz</translation>
    </message>
    <message>
        <source>the skeleton</source>
        <translation>das Skelett</translation>
    </message>
    <message>
        <source>the 3-D points</source>
        <translation>die 3-D-Punkte</translation>
    </message>
    <message>
        <source>%1: the network found no weld (no pixel reaches the mask probability)</source>
        <translation>%1: Das Netz hat keine Naht gefunden (kein Pixel erreicht die Masken-Wahrscheinlichkeit)</translation>
    </message>
    <message>
        <source>Finding the weld…</source>
        <translation>Suche die Naht…</translation>
    </message>
    <message>
        <source>Cancelled; the shown result is unchanged.</source>
        <translation>Abgebrochen; das angezeigte Ergebnis bleibt unverändert.</translation>
    </message>
    <message>
        <source>Confidence: %1 (mean weld probability over the mask)</source>
        <translation>Konfidenz: %1 (mittlere Naht-Wahrscheinlichkeit über der Maske)</translation>
    </message>
    <message>
        <source>Mask: %1 pixels (%2 % of the image)</source>
        <translation>Maske: %1 Pixel (%2 % des Bildes)</translation>
    </message>
    <message>
        <source>ROI: x %1, y %2, %3 × %4 px</source>
        <translation>ROI: x %1, y %2, %3 × %4 px</translation>
    </message>
    <message>
        <source>Network input: %1 × %2 px (image %3 × %4)</source>
        <translation>Netzeingabe: %1 × %2 px (Bild %3 × %4)</translation>
    </message>
    <message>
        <source>Skeleton: %1 samples along %2 px of path (%3 skeleton pixels)</source>
        <translation>Skelett: %1 Stützpunkte entlang %2 px Pfad (%3 Skelettpixel)</translation>
    </message>
    <message>
        <source>Skeleton: none</source>
        <translation>Skelett: keines</translation>
    </message>
    <message>
        <source>3-D seam: %1 points with a depth, %2 samples without; %3 frame points in the ROI</source>
        <translation>3-D-Naht: %1 Punkte mit Tiefe, %2 Stützpunkte ohne; %3 Punkte des Frames im ROI</translation>
    </message>
    <message>
        <source>Time: %1 ms (%2)</source>
        <translation>Zeit: %1 ms (%2)</translation>
    </message>
    <message>
        <source>Network: %1</source>
        <translation>Netz: %1</translation>
    </message>
    <message>
        <source>Found the weld in %1.</source>
        <translation>Naht in %1 gefunden.</translation>
    </message>
    <message>
        <source>No skeleton: %1</source>
        <translation>Kein Skelett: %1</translation>
    </message>
    <message>
        <source>Show in the main window</source>
        <translation>Im Hauptfenster zeigen</translation>
    </message>
    <message>
        <source>Opens the frame&apos;s cloud in the main window (unless it is shown there) and draws the seam&apos;s 3-D samples over it.</source>
        <translation>Öffnet die Punktwolke des Frames im Hauptfenster (sofern sie dort nicht schon angezeigt wird) und zeichnet die 3-D-Stützpunkte der Naht darüber.</translation>
    </message>
</context>
<context>
    <name>wb::SessionManager</name>
    <message>
        <source>The autosaved session was discarded.</source>
        <translation>Die automatisch gespeicherte Sitzung wurde verworfen.</translation>
    </message>
    <message>
        <source>Open re&amp;cipe…</source>
        <translation>Re&amp;zept öffnen…</translation>
    </message>
    <message>
        <source>Runs a recipe file on the shown layer, one new layer per stage</source>
        <translation>Führt eine Rezeptdatei auf dem angezeigten Layer aus, ein neuer Layer pro Schritt</translation>
    </message>
    <message>
        <source>Open sess&amp;ion…</source>
        <translation>S&amp;itzung öffnen…</translation>
    </message>
    <message>
        <source>Save session…</source>
        <translation>Sitzung speichern…</translation>
    </message>
    <message>
        <source>&amp;Presets</source>
        <translation>&amp;Voreinstellungen</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Recover</source>
        <translation>Wiederherstellen</translation>
    </message>
    <message>
        <source>Discard</source>
        <translation>Verwerfen</translation>
    </message>
    <message>
        <source>Running %1…</source>
        <translation>%1 läuft…</translation>
    </message>
    <message>
        <source>%1 cancelled; nothing changed.</source>
        <translation>%1 abgebrochen; nichts geändert.</translation>
    </message>
    <message>
        <source>Open recipe</source>
        <translation>Rezept öffnen</translation>
    </message>
    <message>
        <source>Recipes (*.json);;All files (*)</source>
        <translation>Rezepte (*.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>%1: wait for %2 to finish (or cancel it).</source>
        <translation>%1: Warten Sie, bis %2 fertig ist (oder brechen Sie es ab).</translation>
    </message>
    <message>
        <source>%1: the recipe has no stages; nothing to run.</source>
        <translation>%1: Das Rezept hat keine Schritte; nichts auszuführen.</translation>
    </message>
    <message>
        <source>%1: no layer is shown to run the recipe on; open a scan first.</source>
        <translation>%1: Es wird kein Layer angezeigt, auf dem das Rezept laufen kann; öffnen Sie zuerst einen Scan.</translation>
    </message>
    <message>
        <source>Ran %1: %2 stages, %3 points left</source>
        <translation>%1 ausgeführt: %2 Schritte, %3 Punkte übrig</translation>
    </message>
    <message>
        <source>%1: no scan is open; there is no session to save.</source>
        <translation>%1: Kein Scan geöffnet; es gibt keine Sitzung zu speichern.</translation>
    </message>
    <message>
        <source>Saved the session to %1</source>
        <translation>Sitzung in %1 gespeichert</translation>
    </message>
    <message>
        <source>Save session</source>
        <translation>Sitzung speichern</translation>
    </message>
    <message>
        <source>WeldBench sessions (*.wbsession.json *.json);;All files (*)</source>
        <translation>WeldBench-Sitzungen (*.wbsession.json *.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Open session</source>
        <translation>Sitzung öffnen</translation>
    </message>
    <message>
        <source>%1 The current session stays.</source>
        <translation>%1 Die aktuelle Sitzung bleibt.</translation>
    </message>
    <message>
        <source>Opened the session %1: %2 layers</source>
        <translation>Sitzung %1 geöffnet: %2 Layer</translation>
    </message>
    <message>
        <source>Another WeldBench is running; this window does not autosave.</source>
        <translation>Ein anderes WeldBench läuft; dieses Fenster speichert nicht automatisch.</translation>
    </message>
    <message>
        <source>%1 with %2 layers, saved %3</source>
        <translation>%1 mit %2 Layern, gespeichert %3</translation>
    </message>
    <message>
        <source>WeldBench did not exit cleanly last time. Recover the autosaved session (%1)?</source>
        <translation>WeldBench wurde zuletzt nicht ordnungsgemäß beendet. Die automatisch gespeicherte Sitzung (%1) wiederherstellen?</translation>
    </message>
    <message>
        <source>Autosave failed: %1</source>
        <translation>Automatisches Speichern fehlgeschlagen: %1</translation>
    </message>
</context>
<context>
    <name>wb::StagePanel</name>
    <message>
        <source>Choose from the list</source>
        <translation>Aus der Liste wählen</translation>
    </message>
    <message>
        <source>%1 = %2 is not a %3</source>
        <translation>%1 = %2 ist kein Wert vom Typ %3</translation>
    </message>
    <message>
        <source>Not applied, kept the previous value: %1</source>
        <translation>Nicht übernommen, der vorige Wert bleibt: %1</translation>
    </message>
    <message>
        <source>x </source>
        <translation>x </translation>
    </message>
    <message>
        <source>y </source>
        <translation>y </translation>
    </message>
    <message>
        <source>z </source>
        <translation>z </translation>
    </message>
    <message>
        <source>W </source>
        <translation>W </translation>
    </message>
    <message>
        <source>P </source>
        <translation>P </translation>
    </message>
    <message>
        <source>R </source>
        <translation>R </translation>
    </message>
    <message>
        <source>x, y, z: the translation; W, P, R: degrees about the fixed X, Y, Z axes, R = Rz(R)·Ry(P)·Rx(W).</source>
        <translation>x, y, z: die Verschiebung; W, P, R: Grad um die festen Achsen X, Y, Z, R = Rz(R)·Ry(P)·Rx(W).</translation>
    </message>
</context>
<context>
    <name>wb::StagePresetBar</name>
    <message>
        <source>Type a name for the preset (without / or \) in the preset box, then Save.</source>
        <translation>Geben Sie im Feld einen Namen für die Voreinstellung ein (ohne / oder \) und klicken Sie dann auf Speichern.</translation>
    </message>
    <message>
        <source>The values are not valid; the preset &quot;%1&quot; was not saved.</source>
        <translation>Die Werte sind ungültig; die Voreinstellung „%1“ wurde nicht gespeichert.</translation>
    </message>
    <message>
        <source>Saved the preset &quot;%1&quot;.</source>
        <translation>Voreinstellung „%1“ gespeichert.</translation>
    </message>
    <message>
        <source>it is missing or not a JSON object</source>
        <translation>sie fehlt oder ist kein JSON-Objekt</translation>
    </message>
    <message>
        <source>preset &quot;%1&quot;</source>
        <translation>Voreinstellung „%1“</translation>
    </message>
    <message>
        <source>The preset &quot;%1&quot; cannot be used: %2</source>
        <translation>Die Voreinstellung „%1“ kann nicht verwendet werden: %2</translation>
    </message>
    <message>
        <source>Preset &quot;%1&quot;</source>
        <translation>Voreinstellung „%1“</translation>
    </message>
    <message>
        <source>Deleted the preset &quot;%1&quot;.</source>
        <translation>Voreinstellung „%1“ gelöscht.</translation>
    </message>
    <message>
        <source>Preset:</source>
        <translation>Voreinstellung:</translation>
    </message>
    <message>
        <source>name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Pick a saved preset, or type a name and press Save to keep the current values.</source>
        <translation>Wählen Sie eine gespeicherte Voreinstellung oder geben Sie einen Namen ein und klicken Sie auf Speichern, um die aktuellen Werte zu behalten.</translation>
    </message>
    <message>
        <source>Save</source>
        <translation>Speichern</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Löschen</translation>
    </message>
    <message>
        <source>Deletes the preset named in the box.</source>
        <translation>Löscht die im Feld genannte Voreinstellung.</translation>
    </message>
</context>
<context>
    <name>wb::TJointDrawing</name>
    <message>
        <source>nominal leg</source>
        <translation>Soll-Schenkel</translation>
    </message>
    <message>
        <source>leg min (AWS)</source>
        <translation>Schenkel min (AWS)</translation>
    </message>
    <message>
        <source>Enter the nominal leg to see the AWS D1.1 undersize limit.</source>
        <translation>Geben Sie die Soll-Schenkellänge ein, um die Unterschreitungsgrenze nach AWS D1.1 zu sehen.</translation>
    </message>
    <message>
        <source>nominal a</source>
        <translation>Soll-a</translation>
    </message>
    <message>
        <source>a max (%1)</source>
        <translation>a max (%1)</translation>
    </message>
    <message>
        <source>a min (%1)</source>
        <translation>a min (%1)</translation>
    </message>
    <message>
        <source>Enter the nominal throat to see the ISO 5817 throat limits.</source>
        <translation>Geben Sie die Soll-Nahtdicke ein, um die Nahtdickengrenzen nach ISO 5817 zu sehen.</translation>
    </message>
    <message>
        <source>a %1</source>
        <translation>a %1</translation>
    </message>
    <message>
        <source>c %1</source>
        <translation>c %1</translation>
    </message>
    <message>
        <source>b %1</source>
        <translation>b %1</translation>
    </message>
    <message>
        <source>h %1</source>
        <translation>h %1</translation>
    </message>
    <message>
        <source>toe (base)</source>
        <translation>Nahtübergang (Grundblech)</translation>
    </message>
    <message>
        <source>toe (rib)</source>
        <translation>Nahtübergang (Steg)</translation>
    </message>
    <message>
        <source>Not measured here: %1</source>
        <translation>Hier nicht gemessen: %1</translation>
    </message>
    <message>
        <source>root</source>
        <translation>Wurzel</translation>
    </message>
    <message>
        <source>Cross-section at s = %1 mm</source>
        <translation>Querschnitt bei s = %1 mm</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>leg height h</source>
        <translation>Schenkelhöhe h</translation>
    </message>
    <message>
        <source>leg width b</source>
        <translation>Schenkelbreite b</translation>
    </message>
    <message>
        <source>throat a</source>
        <translation>Nahtdicke a</translation>
    </message>
    <message>
        <source>no measured slices</source>
        <translation>keine gemessenen Schnitte</translation>
    </message>
    <message>
        <source>s along the weld (mm)</source>
        <translation>s entlang der Naht (mm)</translation>
    </message>
    <message>
        <source>mm</source>
        <translation>mm</translation>
    </message>
</context>
<context>
    <name>wb::TJointPdf</name>
    <message>
        <source>page %1</source>
        <translation>Seite %1</translation>
    </message>
    <message>
        <source>T-joint weld report - %1</source>
        <translation>T-Stoß-Nahtbericht - %1</translation>
    </message>
    <message>
        <source>T-joint fillet weld inspection</source>
        <translation>Prüfung der Kehlnaht am T-Stoß</translation>
    </message>
    <message>
        <source>Scan: %1    Date: %2    Points: %3    Method: %4</source>
        <translation>Scan: %1    Datum: %2    Punkte: %3    Methode: %4</translation>
    </message>
    <message>
        <source>seed 002 pipeline (for comparison)</source>
        <translation type="vanished">Seed-002-Pipeline (zum Vergleich)</translation>
    </message>
    <message>
        <source>default (WeldBench)</source>
        <translation>Standard (WeldBench)</translation>
    </message>
    <message>
        <source>Weld length: %1 mm in %2 slices    Nominal throat a: %3    Nominal leg: %4</source>
        <translation>Nahtlänge: %1 mm in %2 Schnitten    Soll-Nahtdicke a: %3    Soll-Schenkellänge: %4</translation>
    </message>
    <message>
        <source>not given</source>
        <translation>nicht angegeben</translation>
    </message>
    <message>
        <source>ISO 5817 level %1 required:</source>
        <translation>ISO 5817, Bewertungsgruppe %1 gefordert:</translation>
    </message>
    <message>
        <source>Welding angle %1 ± %2 deg (from the two plate planes).</source>
        <translation>Schweißwinkel %1 ± %2 deg (aus den beiden Blechebenen).</translation>
    </message>
    <message>
        <source>Warning: %1</source>
        <translation>Warnung: %1</translation>
    </message>
    <message>
        <source>Measurements along the weld</source>
        <translation>Messwerte entlang der Naht</translation>
    </message>
    <message>
        <source>leg height h, root to toe on the rib (mm)</source>
        <translation>Schenkelhöhe h, Wurzel bis Nahtübergang am Steg (mm)</translation>
    </message>
    <message>
        <source>leg width b, root to toe on the base (mm)</source>
        <translation>Schenkelbreite b, Wurzel bis Nahtübergang am Grundblech (mm)</translation>
    </message>
    <message>
        <source>throat a (mm)</source>
        <translation>Nahtdicke a (mm)</translation>
    </message>
    <message>
        <source>convexity (mm, negative = concave)</source>
        <translation>Überwölbung (mm, negativ = hohl)</translation>
    </message>
    <message>
        <source>face width, toe to toe (mm)</source>
        <translation>Nahtbreite, Nahtübergang bis Nahtübergang (mm)</translation>
    </message>
    <message>
        <source>asymmetry |h - b| (mm)</source>
        <translation>Asymmetrie |h - b| (mm)</translation>
    </message>
    <message>
        <source>toe angle on the base (deg)</source>
        <translation>Nahtübergangswinkel am Grundblech (deg)</translation>
    </message>
    <message>
        <source>toe angle on the rib (deg)</source>
        <translation>Nahtübergangswinkel am Steg (deg)</translation>
    </message>
    <message>
        <source>cross-section area (mm²)</source>
        <translation>Querschnittsfläche (mm²)</translation>
    </message>
    <message>
        <source>quantity</source>
        <translation>Größe</translation>
    </message>
    <message>
        <source>mean</source>
        <translation>Mittelwert</translation>
    </message>
    <message>
        <source>min</source>
        <translation>Min.</translation>
    </message>
    <message>
        <source>max</source>
        <translation>Max.</translation>
    </message>
    <message>
        <source>std</source>
        <translation>Std.-Abw.</translation>
    </message>
    <message>
        <source>std. error</source>
        <translation>Std.-Fehler</translation>
    </message>
    <message>
        <source>slices</source>
        <translation>Schnitte</translation>
    </message>
    <message>
        <source>not measured</source>
        <translation>nicht gemessen</translation>
    </message>
    <message>
        <source>Plate noise %1 mm (RMS about the fitted planes), point spacing about %2 mm.</source>
        <translation>Blechrauschen %1 mm (RMS um die angepassten Ebenen), Punktabstand etwa %2 mm.</translation>
    </message>
    <message>
        <source>Leg height h, leg width b and throat a along the weld</source>
        <translation>Schenkelhöhe h, Schenkelbreite b und Nahtdicke a entlang der Naht</translation>
    </message>
    <message>
        <source>ISO 5817 quality levels</source>
        <translation>Bewertungsgruppen nach ISO 5817</translation>
    </message>
    <message>
        <source>AWS D1.1 fillet weld profile</source>
        <translation>Kehlnahtprofil nach AWS D1.1</translation>
    </message>
    <message>
        <source>One cross-section (the middle of the weld)</source>
        <translation>Ein Querschnitt (die Mitte der Naht)</translation>
    </message>
    <message>
        <source>leg height h: %1 mm</source>
        <translation>Schenkelhöhe h: %1 mm</translation>
    </message>
    <message>
        <source>leg width b: %1 mm</source>
        <translation>Schenkelbreite b: %1 mm</translation>
    </message>
    <message>
        <source>throat a: %1 mm</source>
        <translation>Nahtdicke a: %1 mm</translation>
    </message>
    <message>
        <source>convexity: %1 mm</source>
        <translation>Überwölbung: %1 mm</translation>
    </message>
    <message>
        <source>convexity: not measured</source>
        <translation>Überwölbung: nicht gemessen</translation>
    </message>
    <message>
        <source>toe angles, base / rib: %1 / %2 deg</source>
        <translation>Nahtübergangswinkel, Grundblech / Steg: %1 / %2 deg</translation>
    </message>
    <message>
        <source>area: %1 mm²</source>
        <translation>Fläche: %1 mm²</translation>
    </message>
    <message>
        <source>points in the slice: %1</source>
        <translation>Punkte im Schnitt: %1</translation>
    </message>
    <message>
        <source>Blue: the scan&apos;s points in the slice; orange: the fitted face; dashed: the line through the toes; green: the throat; red: the legs from the root line; purple: the convexity.</source>
        <translation>Blau: die Punkte des Scans im Schnitt; orange: die angepasste Nahtoberfläche; gestrichelt: die Linie durch die Nahtübergänge; grün: die Nahtdicke; rot: die Schenkel ab der Wurzellinie; violett: die Überwölbung.</translation>
    </message>
    <message>
        <source>Slices (ISO 5817 verdict at level %1)</source>
        <translation>Schnitte (ISO-5817-Bewertung in Gruppe %1)</translation>
    </message>
    <message>
        <source>s (mm)</source>
        <translation>s (mm)</translation>
    </message>
    <message>
        <source>h (mm)</source>
        <translation>h (mm)</translation>
    </message>
    <message>
        <source>b (mm)</source>
        <translation>b (mm)</translation>
    </message>
    <message>
        <source>a (mm)</source>
        <translation>a (mm)</translation>
    </message>
    <message>
        <source>convexity</source>
        <translation>Überwölbung</translation>
    </message>
    <message>
        <source>min toe angle</source>
        <translation>min. Nahtübergangswinkel</translation>
    </message>
    <message>
        <source>verdict</source>
        <translation>Bewertung</translation>
    </message>
    <message>
        <source>Method and limits</source>
        <translation>Methode und Grenzwerte</translation>
    </message>
    <message>
        <source>Limits: %1 (%2) and %3 (%4). The tables are data files; check them against the editions on the drawing. Generated by %5 on %6.</source>
        <translation>Grenzwerte: %1 (%2) und %3 (%4). Die Tabellen sind Datendateien; prüfen Sie sie gegen die Ausgaben auf der Zeichnung. Erstellt von %5 am %6.</translation>
    </message>
    <message>
        <source>region growing and FPFH (for comparison)</source>
        <translation>Regionenwachstum und FPFH (zum Vergleich)</translation>
    </message>
</context>
<context>
    <name>wb::UcsPage</name>
    <message>
        <source>  (rotation | translation, mm)</source>
        <translation>  (Rotation | Translation, mm)</translation>
    </message>
    <message>
        <source>Inputs</source>
        <translation>Eingaben</translation>
    </message>
    <message>
        <source>the scan loaded in the main window, or a scan file</source>
        <translation>der im Hauptfenster geladene Scan oder eine Scandatei</translation>
    </message>
    <message>
        <source>Open scan…</source>
        <translation>Scan öffnen…</translation>
    </message>
    <message>
        <source>Scan</source>
        <translation>Scan</translation>
    </message>
    <message>
        <source>(no scan)</source>
        <translation>(kein Scan)</translation>
    </message>
    <message>
        <source>CSV x,y,z[,name] in the robot base, rows PA, PB, PC, …; empty: camera only</source>
        <translation>CSV x,y,z[,Name] in der Roboterbasis, Zeilen PA, PB, PC, …; leer: nur Kamera</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Durchsuchen…</translation>
    </message>
    <message>
        <source>Taught points</source>
        <translation>Eingelernte Punkte</translation>
    </message>
    <message>
        <source>as many as found</source>
        <translation>so viele wie gefunden</translation>
    </message>
    <message>
        <source>Fix the machined half-angle at</source>
        <translation>Gefertigten Halbwinkel festhalten bei</translation>
    </message>
    <message>
        <source>Vendor (KUKA, Fanuc, Yaskawa)</source>
        <translation type="vanished">Hersteller (KUKA, Fanuc, Yaskawa)</translation>
    </message>
    <message>
        <source>Paper (seed 003)</source>
        <translation type="vanished">Paper (Seed 003)</translation>
    </message>
    <message>
        <source>Points after PC are checkpoints (not in the fit)</source>
        <translation>Punkte nach PC sind Kontrollpunkte (nicht in der Anpassung)</translation>
    </message>
    <message>
        <source>Checkpoints</source>
        <translation>Kontrollpunkte</translation>
    </message>
    <message>
        <source>Calibrate</source>
        <translation>Kalibrieren</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Save result…</source>
        <translation>Ergebnis speichern…</translation>
    </message>
    <message>
        <source>camera_T_ucs, base_T_ucs and base_T_camera after a calibration</source>
        <translation>camera_T_ucs, base_T_ucs und base_T_camera nach einer Kalibrierung</translation>
    </message>
    <message>
        <source>Block</source>
        <translation>Block</translation>
    </message>
    <message>
        <source>Apex x (mm)</source>
        <translation>Spitze x (mm)</translation>
    </message>
    <message>
        <source>Apex y (mm)</source>
        <translation>Spitze y (mm)</translation>
    </message>
    <message>
        <source>Apex z (mm)</source>
        <translation>Spitze z (mm)</translation>
    </message>
    <message>
        <source>Axis</source>
        <translation>Achse</translation>
    </message>
    <message>
        <source>Half-angle (°)</source>
        <translation>Halbwinkel (°)</translation>
    </message>
    <message>
        <source>RMS (mm)</source>
        <translation>RMS (mm)</translation>
    </message>
    <message>
        <source>Points</source>
        <translation>Punkte</translation>
    </message>
    <message>
        <source>Apex σ x, y, z (mm)</source>
        <translation>Spitze σ x, y, z (mm)</translation>
    </message>
    <message>
        <source>Point</source>
        <translation>Punkt</translation>
    </message>
    <message>
        <source>Role</source>
        <translation>Rolle</translation>
    </message>
    <message>
        <source>Camera X</source>
        <translation>Kamera X</translation>
    </message>
    <message>
        <source>Camera Y</source>
        <translation>Kamera Y</translation>
    </message>
    <message>
        <source>Camera Z</source>
        <translation>Kamera Z</translation>
    </message>
    <message>
        <source>Robot X</source>
        <translation>Roboter X</translation>
    </message>
    <message>
        <source>Robot Y</source>
        <translation>Roboter Y</translation>
    </message>
    <message>
        <source>Robot Z</source>
        <translation>Roboter Z</translation>
    </message>
    <message>
        <source>ΔX</source>
        <translation>ΔX</translation>
    </message>
    <message>
        <source>ΔY</source>
        <translation>ΔY</translation>
    </message>
    <message>
        <source>ΔZ</source>
        <translation>ΔZ</translation>
    </message>
    <message>
        <source>|Δ| (mm)</source>
        <translation>|Δ| (mm)</translation>
    </message>
    <message>
        <source>Positions in the user frame (mm): the fitted apex through base_T_camera (camera) and the taught point (robot); Δ = camera − robot.</source>
        <translation>Positionen im Benutzerkoordinatensystem (mm): die angepasste Spitze über base_T_camera (Kamera) und der eingelernte Punkt (Roboter); Δ = Kamera − Roboter.</translation>
    </message>
    <message>
        <source>&lt;b&gt;Fitted cones&lt;/b&gt; (scan frame)</source>
        <translation>&lt;b&gt;Angepasste Kegel&lt;/b&gt; (Scan-Koordinatensystem)</translation>
    </message>
    <message>
        <source>&lt;b&gt;Residuals and checkpoints&lt;/b&gt; (user frame, camera − robot, as seed 003 table 2)</source>
        <translation type="vanished">&lt;b&gt;Residuen und Kontrollpunkte&lt;/b&gt; (Benutzerkoordinatensystem, Kamera − Roboter, wie Seed 003, Tabelle 2)</translation>
    </message>
    <message>
        <source>Z = (PC−PA) × (PB−PA), as seed 003 writes it: the vendor frame turned 180° about X (Z and Y flipped).</source>
        <translation type="vanished">Z = (PC−PA) × (PB−PA), wie Seed 003 es schreibt: das Herstellerkoordinatensystem um 180° um X gedreht (Z und Y gespiegelt).</translation>
    </message>
    <message>
        <source>Origin PA, X towards PB, Z = (PB−PA) × (PC−PA), Y = Z × X: the robot&apos;s three-point user frame.</source>
        <translation type="vanished">Ursprung PA, X Richtung PB, Z = (PB−PA) × (PC−PA), Y = Z × X: das Dreipunkt-Benutzerkoordinatensystem des Roboters.</translation>
    </message>
    <message>
        <source>%1: %2 points, %3 × %4 × %5 mm</source>
        <translation>%1: %2 Punkte, %3 × %4 × %5 mm</translation>
    </message>
    <message>
        <source>Under 5 mm across: probably in metres. Scale it to millimetres in the main window (or convert the file) before calibrating.</source>
        <translation>Kleiner als 5 mm: wohl in Metern. Skalieren Sie den Scan vor dem Kalibrieren im Hauptfenster auf Millimeter (oder konvertieren Sie die Datei).</translation>
    </message>
    <message>
        <source>Reading %1…</source>
        <translation>%1 wird gelesen…</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>Abgebrochen.</translation>
    </message>
    <message>
        <source>Scan not read: %1</source>
        <translation>Scan nicht gelesen: %1</translation>
    </message>
    <message>
        <source>Scan read. Choose the taught points (or none for the camera side only) and calibrate.</source>
        <translation>Scan gelesen. Wählen Sie die eingelernten Punkte (oder keine, nur für die Kameraseite) und kalibrieren Sie.</translation>
    </message>
    <message>
        <source>(no taught points: the user frame in the camera only)</source>
        <translation>(keine eingelernten Punkte: das Benutzerkoordinatensystem nur in der Kamera)</translation>
    </message>
    <message>
        <source>%1 (%2) mm, line %3</source>
        <translation>%1 (%2) mm, Zeile %3</translation>
    </message>
    <message>
        <source>… and %1 more</source>
        <translation>… und %1 weitere</translation>
    </message>
    <message numerus="yes">
        <source>%n point(s) read from %1:</source>
        <translation>
            <numerusform>%n Punkt aus %1 gelesen:</numerusform>
            <numerusform>%n Punkte aus %1 gelesen:</numerusform>
        </translation>
    </message>
    <message>
        <source>At least 3 (PA, PB, PC) are needed.</source>
        <translation>Mindestens 3 (PA, PB, PC) werden benötigt.</translation>
    </message>
    <message>
        <source>Point clouds (%1);;All files (*)</source>
        <translation>Punktwolken (%1);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Open the scan of the cone blocks</source>
        <translation>Scan der Kegelblöcke öffnen</translation>
    </message>
    <message>
        <source>CSV (*.csv *.txt)</source>
        <translation>CSV (*.csv *.txt)</translation>
    </message>
    <message>
        <source>No scan: open the scan of the cone blocks first.</source>
        <translation>Kein Scan: Öffnen Sie zuerst den Scan der Kegelblöcke.</translation>
    </message>
    <message>
        <source>Finding the blocks and fitting the cones…</source>
        <translation>Blöcke werden gesucht und Kegel angepasst…</translation>
    </message>
    <message>
        <source>Not calibrated: %1</source>
        <translation>Nicht kalibriert: %1</translation>
    </message>
    <message numerus="yes">
        <source>%n cone(s) fitted</source>
        <translation>
            <numerusform>%n Kegel angepasst</numerusform>
            <numerusform>%n Kegel angepasst</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>; base_T_camera from %n taught point(s), residual RMS %1 mm</source>
        <translation>
            <numerusform>; base_T_camera aus %n eingelerntem Punkt, Residuen-RMS %1 mm</numerusform>
            <numerusform>; base_T_camera aus %n eingelernten Punkten, Residuen-RMS %1 mm</numerusform>
        </translation>
    </message>
    <message>
        <source>; no taught points: the user frame in the camera only</source>
        <translation>; keine eingelernten Punkte: das Benutzerkoordinatensystem nur in der Kamera</translation>
    </message>
    <message>
        <source>(unmatched)</source>
        <translation>(nicht zugeordnet)</translation>
    </message>
    <message>
        <source>checkpoint</source>
        <translation>Kontrollpunkt</translation>
    </message>
    <message>
        <source>fit</source>
        <translation>Anpassung</translation>
    </message>
    <message>
        <source>mean |Δ|</source>
        <translation>Mittel |Δ|</translation>
    </message>
    <message>
        <source>Fit</source>
        <translation>Anpassung</translation>
    </message>
    <message>
        <source>RMS</source>
        <translation>RMS</translation>
    </message>
    <message>
        <source>base_T_ucs, base_T_camera: need the taught points.</source>
        <translation>base_T_ucs, base_T_camera: benötigen die eingelernten Punkte.</translation>
    </message>
    <message>
        <source>Save the user frame calibration</source>
        <translation>Kalibrierung des Benutzerkoordinatensystems speichern</translation>
    </message>
    <message>
        <source>JSON (*.json)</source>
        <translation>JSON (*.json)</translation>
    </message>
    <message>
        <source>Saved %1.</source>
        <translation>%1 gespeichert.</translation>
    </message>
    <message>
        <source>&lt;b&gt;Residuals and checkpoints&lt;/b&gt; (user frame, camera − robot, as in Li et al. 2025, table 2)</source>
        <translation>&lt;b&gt;Residuen und Kontrollpunkte&lt;/b&gt; (Benutzerkoordinatensystem, Kamera − Roboter, wie bei Li et al. 2025, Tabelle 2)</translation>
    </message>
</context>
<context>
    <name>wb::WeldStandards</name>
    <message>
        <source>every check within its limits</source>
        <translation>jede Prüfung innerhalb ihrer Grenzen</translation>
    </message>
    <message>
        <source>pass</source>
        <translation>bestanden</translation>
    </message>
    <message>
        <source>fail</source>
        <translation>nicht bestanden</translation>
    </message>
    <message>
        <source>not graded</source>
        <translation>nicht bewertet</translation>
    </message>
    <message>
        <source>not measured</source>
        <translation>nicht gemessen</translation>
    </message>
    <message>
        <source>not checked</source>
        <translation>nicht geprüft</translation>
    </message>
    <message>
        <source>unlimited</source>
        <translation>unbegrenzt</translation>
    </message>
    <message>
        <source>statically loaded</source>
        <translation>statisch belastet</translation>
    </message>
    <message>
        <source>Excessive convexity</source>
        <translation>Zu große Nahtüberhöhung</translation>
    </message>
    <message>
        <source>Excessive throat thickness</source>
        <translation>Zu große Kehlnahtdicke</translation>
    </message>
    <message>
        <source>Throat thickness too small</source>
        <translation>Zu kleine Kehlnahtdicke</translation>
    </message>
    <message>
        <source>Excessive asymmetry of fillet weld (unequal legs)</source>
        <translation>Übermäßige Ungleichschenkligkeit der Kehlnaht (ungleiche Schenkel)</translation>
    </message>
    <message>
        <source>Incorrect weld toe</source>
        <translation>Schroffer Nahtübergang</translation>
    </message>
    <message>
        <source>Undersized fillet weld (smaller leg under the nominal size)</source>
        <translation>Zu kleine Kehlnaht (kleinerer Schenkel unter dem Nennmaß)</translation>
    </message>
</context>
<context>
    <name>wb::Workbench</name>
    <message>
        <source>Apply %1</source>
        <translation>%1 anwenden</translation>
    </message>
    <message>
        <source>Delete layer %1</source>
        <translation>Layer %1 löschen</translation>
    </message>
    <message>
        <source>Suggest threshold</source>
        <translation>Schwelle vorschlagen</translation>
    </message>
    <message>
        <source>3 × the robust sigma (1.4826 · MAD) of the distances near the plane, or the valley of the histogram when it is nearer.</source>
        <translation>3 × die robuste Standardabweichung (1,4826 · MAD) der Abstände nahe der Ebene, oder das Tal des Histogramms, wenn es näher liegt.</translation>
    </message>
    <message>
        <source>Apply (new layer)</source>
        <translation>Anwenden (neuer Layer)</translation>
    </message>
    <message>
        <source>Makes a new layer from the kept points; the original layer stays.</source>
        <translation>Erzeugt aus den behaltenen Punkten einen neuen Layer; der ursprüngliche bleibt.</translation>
    </message>
    <message>
        <source>Layers</source>
        <translation>Layer</translation>
    </message>
    <message>
        <source>%1 ms</source>
        <translation>%1 ms</translation>
    </message>
    <message>
        <source>Inliers %1, outliers %2; keeps %3</source>
        <translation>Inlier %1, Ausreißer %2; behält %3</translation>
    </message>
    <message>
        <source>%1 clusters, %2 points in them, %3 unassigned</source>
        <translation>%1 Cluster, %2 Punkte darin, %3 ohne Zuordnung</translation>
    </message>
    <message>
        <source>%1 points in, %2 out</source>
        <translation>%1 Punkte hinein, %2 heraus</translation>
    </message>
    <message>
        <source>Kept %1, removed %2</source>
        <translation>Behalten %1, entfernt %2</translation>
    </message>
    <message>
        <source>The result is empty: no point is kept with these values.</source>
        <translation>Das Ergebnis ist leer: Mit diesen Werten bleibt kein Punkt übrig.</translation>
    </message>
    <message>
        <source>Suggested %1 mm (noise sigma %2 mm, valley at %3 mm)</source>
        <translation>Vorschlag %1 mm (Rausch-Sigma %2 mm, Tal bei %3 mm)</translation>
    </message>
    <message>
        <source>Suggested %1 mm (3 × noise sigma %2 mm)</source>
        <translation>Vorschlag %1 mm (3 × Rausch-Sigma %2 mm)</translation>
    </message>
    <message>
        <source>The preview is not ready yet; apply again when the counts are shown.</source>
        <translation>Die Vorschau ist noch nicht fertig; erneut anwenden, sobald die Anzahlen angezeigt werden.</translation>
    </message>
    <message>
        <source>The result is empty: nothing to apply.</source>
        <translation>Das Ergebnis ist leer: Es gibt nichts anzuwenden.</translation>
    </message>
    <message>
        <source>%1 (%2 points)</source>
        <translation>%1 (%2 Punkte)</translation>
    </message>
    <message>
        <source>Saved the recipe (%1 stages) to %2</source>
        <translation>Rezept (%1 Schritte) in %2 gespeichert</translation>
    </message>
    <message numerus="yes">
        <source>; %n model(s)</source>
        <translation>
            <numerusform>; %n Modell</numerusform>
            <numerusform>; %n Modelle</numerusform>
        </translation>
    </message>
    <message>
        <source>Run a preview first: the suggestion needs the distances to a model.</source>
        <translation>Zuerst eine Vorschau berechnen: Der Vorschlag braucht die Abstände zu einem Modell.</translation>
    </message>
    <message>
        <source>No suggestion: the distances show no noise level (too few points near the model).</source>
        <translation>Kein Vorschlag: Die Abstände zeigen kein Rauschniveau (zu wenige Punkte nahe dem Modell).</translation>
    </message>
    <message>
        <source>Distance to the model</source>
        <translation>Abstand zum Modell</translation>
    </message>
    <message>
        <source>mm</source>
        <translation>mm</translation>
    </message>
    <message>
        <source>Show all distances</source>
        <translation>Alle Abstände zeigen</translation>
    </message>
    <message>
        <source>Off: the histogram spans %1 times the threshold on each side of the model, the band itself; the points beyond are counted above it. On: the histogram spans every distance.</source>
        <translation>Aus: Das Histogramm zeigt auf jeder Seite des Modells das %1-Fache der Schwelle, also das Band selbst; die Punkte außerhalb werden darüber gezählt. Ein: Das Histogramm zeigt alle Abstände.</translation>
    </message>
    <message>
        <source>Could not save %1</source>
        <translation>%1 konnte nicht gespeichert werden</translation>
    </message>
    <message>
        <source>Could not save the layer to %1.</source>
        <translation>Der Layer konnte nicht nach %1 gespeichert werden.</translation>
    </message>
    <message>
        <source>PCD, binary (*.pcd)</source>
        <translation>PCD, binär (*.pcd)</translation>
    </message>
    <message>
        <source>PLY, binary (*.ply)</source>
        <translation>PLY, binär (*.ply)</translation>
    </message>
    <message>
        <source>Save layer as cloud</source>
        <translation>Layer als Punktwolke speichern</translation>
    </message>
    <message>
        <source>Saved layer %1 (%2 points) to %3</source>
        <translation>Layer %1 (%2 Punkte) nach %3 gespeichert</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Stops the preview; change a value to run it again.</source>
        <translation>Hält die Vorschau an; ändern Sie einen Wert, um sie erneut zu starten.</translation>
    </message>
    <message>
        <source>Computing the preview</source>
        <translation>Die Vorschau wird berechnet</translation>
    </message>
    <message>
        <source>Preview cancelled; change a value to run it again.</source>
        <translation>Vorschau abgebrochen; ändern Sie einen Wert, um sie erneut zu starten.</translation>
    </message>
    <message>
        <source>Applying as soon as the preview is ready…</source>
        <translation>Wird angewendet, sobald die Vorschau fertig ist…</translation>
    </message>
</context>
</TS>
