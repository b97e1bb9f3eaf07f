<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>main</name>
    <message>
        <source>WeldBench: calibration and inspection workbench for robotic welding cells.</source>
        <translation>WeldBench：机器人焊接单元的标定与检测工作台。</translation>
    </message>
    <message>
        <source>Load the scan, save a PNG of the window to FILE and exit.</source>
        <translation>加载扫描，将窗口截图保存为 PNG 文件 FILE 后退出。</translation>
    </message>
    <message>
        <source>Window size for --screenshot (default 1280x800).</source>
        <translation>--screenshot 的窗口尺寸（默认 1280x800）。</translation>
    </message>
    <message>
        <source>User-interface language: en, de or zh_CN.</source>
        <translation>界面语言：en、de 或 zh_CN。</translation>
    </message>
    <message>
        <source>A point cloud file to open.</source>
        <translation>要打开的点云文件。</translation>
    </message>
</context>
<context>
    <name>wb::CloudView</name>
    <message>
        <source>Eye-dome lighting does not work with this OpenGL driver.</source>
        <translation>此 OpenGL 驱动不支持眼罩光照（EDL）。</translation>
    </message>
    <message>
        <source>Point (%1, %2, %3) mm</source>
        <translation>点 (%1, %2, %3) mm</translation>
    </message>
    <message>
        <source>Distance %1 mm (dx %2, dy %3, dz %4 mm)</source>
        <translation>距离 %1 mm（dx %2，dy %3，dz %4 mm）</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>Scale &amp;bar</source>
        <translation>比例尺(&amp;B)</translation>
    </message>
    <message>
        <source>Look along the model &amp;normal</source>
        <translation>沿模型法线观察(&amp;N)</translation>
    </message>
    <message>
        <source>&amp;Eye-dome lighting</source>
        <translation>眼罩光照 EDL(&amp;E)</translation>
    </message>
    <message>
        <source>Looks along the normal of the fitted plane of the current preview.</source>
        <translation>沿当前预览中拟合平面的法线方向观察。</translation>
    </message>
</context>
<context>
    <name>wb::ClusterTable</name>
    <message>
        <source>Click a row to highlight that cluster in the view; click it again to show all.</source>
        <translation>单击一行可在视图中突出显示该聚类；再次单击则显示全部。</translation>
    </message>
    <message>
        <source>Id</source>
        <translation>编号</translation>
    </message>
    <message>
        <source>Points</source>
        <translation>点数</translation>
    </message>
    <message>
        <source>Centroid (mm)</source>
        <translation>质心 (mm)</translation>
    </message>
    <message>
        <source>Extent (mm)</source>
        <translation>范围 (mm)</translation>
    </message>
    <message>
        <source>Centroid (mm): %1</source>
        <translation>质心 (mm)：%1</translation>
    </message>
    <message>
        <source>Extent along x, y, z (mm): %1</source>
        <translation>沿 x、y、z 的范围 (mm)：%1</translation>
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
        <translation>控制上限</translation>
    </message>
    <message>
        <source>LCL</source>
        <translation>控制下限</translation>
    </message>
    <message>
        <source>CL</source>
        <translation>中心线</translation>
    </message>
    <message>
        <source>USL</source>
        <translation>规格上限</translation>
    </message>
    <message>
        <source>LSL</source>
        <translation>规格下限</translation>
    </message>
    <message>
        <source>USL %1 ↑</source>
        <translation>规格上限 %1 ↑</translation>
    </message>
    <message>
        <source>LSL %1 ↓</source>
        <translation>规格下限 %1 ↓</translation>
    </message>
    <message>
        <source>Point %1: %2</source>
        <translation>点 %1：%2</translation>
    </message>
</context>
<context>
    <name>wb::ExportDialog</name>
    <message>
        <source>Export robot program</source>
        <translation>导出机器人程序</translation>
    </message>
    <message>
        <source>Plan:</source>
        <translation>规划：</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>浏览…</translation>
    </message>
    <message>
        <source>Controller:</source>
        <translation>控制器：</translation>
    </message>
    <message>
        <source>Warnings:</source>
        <translation>警告：</translation>
    </message>
    <message>
        <source>Save program…</source>
        <translation>保存程序…</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>关闭</translation>
    </message>
    <message>
        <source>a plan JSON file (from mesh --plan, a seam planner or by hand)</source>
        <translation>规划 JSON 文件（来自 mesh --plan、焊缝规划器或手工编写）</translation>
    </message>
    <message>
        <source>Choose a plan to see its program.</source>
        <translation>选择一个规划以查看其程序。</translation>
    </message>
    <message>
        <source>Refused: %1</source>
        <translation>已拒绝：%1</translation>
    </message>
    <message>
        <source>%1: %2 moves in %3 file(s), %4 warning(s).</source>
        <translation>%1：%3 个文件中共 %2 条运动指令，%4 条警告。</translation>
    </message>
    <message>
        <source>Open plan</source>
        <translation>打开规划</translation>
    </message>
    <message>
        <source>Plans (*.json);;All files (*)</source>
        <translation>规划 (*.json);;所有文件 (*)</translation>
    </message>
    <message>
        <source>%1: the file name must be the program name %2 for this controller</source>
        <translation>%1：此控制器要求文件名与程序名 %2 相同</translation>
    </message>
    <message>
        <source>Saved %1.</source>
        <translation>已保存 %1。</translation>
    </message>
    <message>
        <source>Save program</source>
        <translation>保存程序</translation>
    </message>
    <message>
        <source>Program (*%1)</source>
        <translation>程序 (*%1)</translation>
    </message>
    <message>
        <source>Plan in the camera frame</source>
        <translation>计划位于相机坐标系</translation>
    </message>
    <message>
        <source>The plan is in the camera frame, not in the robot base or a user frame: the program would send the robot to the wrong place.

Plan with a hand-eye result and the shooting pose, or a UCS result (Robot frame on the planning page).

Save it anyway, with the warning in its header?</source>
        <translation>该计划位于相机坐标系，而不是机器人基坐标系或用户坐标系：程序会把机器人送到错误的位置。

请使用手眼标定结果和拍摄位姿，或使用 UCS 结果进行规划（规划页面上的“机器人坐标系”）。

仍要保存（程序头中带有警告）吗？</translation>
    </message>
    <message>
        <source>Not saved: the plan is in the camera frame.</source>
        <translation>未保存：该计划位于相机坐标系。</translation>
    </message>
</context>
<context>
    <name>wb::FrameDock</name>
    <message>
        <source>Frame</source>
        <translation>帧</translation>
    </message>
    <message>
        <source>Open &amp;frame…</source>
        <translation>打开帧(&amp;F)…</translation>
    </message>
    <message>
        <source>A camera frame (image, organised cloud or depth image, intrinsics) or a stereo pair, shown beside the 3-D view; the frame&apos;s cloud becomes the scan</source>
        <translation>相机帧（图像、有序点云或深度图、内参）或立体图像对，显示在三维视图旁；帧的点云成为扫描</translation>
    </message>
</context>
<context>
    <name>wb::FrameFileRows</name>
    <message>
        <source>Images (*.png *.tif *.tiff *.jpg *.jpeg *.bmp);;All files (*)</source>
        <translation>图像 (*.png *.tif *.tiff *.jpg *.jpeg *.bmp);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Left image:</source>
        <translation>左图像：</translation>
    </message>
    <message>
        <source>the left camera&apos;s image</source>
        <translation>左相机的图像</translation>
    </message>
    <message>
        <source>Open the left image</source>
        <translation>打开左图像</translation>
    </message>
    <message>
        <source>Right image:</source>
        <translation>右图像：</translation>
    </message>
    <message>
        <source>Open the right image</source>
        <translation>打开右图像</translation>
    </message>
    <message>
        <source>Calibration:</source>
        <translation>标定：</translation>
    </message>
    <message>
        <source>Open the stereo calibration</source>
        <translation>打开立体标定</translation>
    </message>
    <message>
        <source>Stereo calibrations (*.yaml *.yml *.xml *.json);;All files (*)</source>
        <translation>立体标定 (*.yaml *.yml *.xml *.json);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Image:</source>
        <translation>图像：</translation>
    </message>
    <message>
        <source>grey or colour image, 8- or 16-bit</source>
        <translation>灰度或彩色图像，8 位或 16 位</translation>
    </message>
    <message>
        <source>Open an image</source>
        <translation>打开图像</translation>
    </message>
    <message>
        <source>Cloud or depth:</source>
        <translation>点云或深度：</translation>
    </message>
    <message>
        <source>Open the frame&apos;s cloud or depth image</source>
        <translation>打开该帧的点云或深度图像</translation>
    </message>
    <message>
        <source>Organised clouds and depth images (*.pcd *.png *.tif *.tiff);;All files (*)</source>
        <translation>有序点云和深度图像 (*.pcd *.png *.tif *.tiff);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Intrinsics:</source>
        <translation>内参：</translation>
    </message>
    <message>
        <source>Open the camera intrinsics</source>
        <translation>打开相机内参</translation>
    </message>
    <message>
        <source>Intrinsics (*.yaml *.yml *.xml *.json);;All files (*)</source>
        <translation>内参 (*.yaml *.yml *.xml *.json);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>浏览…</translation>
    </message>
</context>
<context>
    <name>wb::FrameView</name>
    <message>
        <source>Rectifying…</source>
        <translation>正在校正…</translation>
    </message>
    <message>
        <source>Rectified</source>
        <translation>已校正</translation>
    </message>
    <message>
        <source>Both images remapped through the pair&apos;s calibration (cv::stereoRectify), with horizontal lines every %1 px: a point lies on the same line in both images when the rectification is right</source>
        <translation>两幅图像按该图像对的标定重映射（cv::stereoRectify），每 %1 像素画一条水平线：校正正确时，一个点在两幅图像中位于同一条线上</translation>
    </message>
    <message>
        <source>Open a frame (File &gt; Open frame…) or drop a folder holding one.</source>
        <translation>请打开一帧（文件 &gt; 打开帧…）或拖入包含帧的文件夹。</translation>
    </message>
    <message>
        <source>Left image: u %1, v %2</source>
        <translation>左图：u %1，v %2</translation>
    </message>
    <message>
        <source>Right image: u %1, v %2</source>
        <translation>右图：u %1，v %2</translation>
    </message>
    <message>
        <source>Rectified pair: a point lies on the same green line in both images.</source>
        <translation>已校正的图像对：一个点在两幅图像中位于同一条绿线上。</translation>
    </message>
    <message>
        <source>Stereo pair as read; tick Rectified to check the calibration.</source>
        <translation>按读取原样显示的立体图像对；勾选“已校正”以检查标定。</translation>
    </message>
    <message>
        <source>3-D point (%1, %2, %3) mm at pixel u %4, v %5</source>
        <translation>三维点 (%1, %2, %3) mm，位于像素 u %4，v %5</translation>
    </message>
    <message>
        <source>Hover over a pixel for its 3-D point; click to mark it in the 3-D view.</source>
        <translation>将鼠标悬停在像素上可查看其三维点；单击可在三维视图中标记。</translation>
    </message>
    <message>
        <source>u %1, v %2: no depth</source>
        <translation>u %1，v %2：无深度</translation>
    </message>
    <message>
        <source>u %1, v %2: x %3, y %4, z %5 mm</source>
        <translation>u %1，v %2：x %3，y %4，z %5 mm</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
</context>
<context>
    <name>wb::GrooveSectionView</name>
    <message>
        <source>x across (mm)   ·   z up from the top surface (mm)   ·   equal scale</source>
        <translation>x 横向 (mm)   ·   z 距上表面高度 (mm)   ·   等比例</translation>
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
        <translation>● 截面点   — 板材上表面   — 坡口面   ○ Pt1-Pt4</translation>
    </message>
    <message>
        <source>Rejected (%1): the feature points are filled from its neighbours</source>
        <translation>已剔除（%1）：特征点由相邻截面补全</translation>
    </message>
    <message>
        <source>No bead layout: %1</source>
        <translation>无焊道布置：%1</translation>
    </message>
    <message>
        <source>layer %1</source>
        <translation>第 %1 层</translation>
    </message>
</context>
<context>
    <name>wb::HandEyePage</name>
    <message>
        <source>Inputs</source>
        <translation>输入</translation>
    </message>
    <message>
        <source>Eye-in-hand (camera on the flange)</source>
        <translation>眼在手上（相机装在法兰上）</translation>
    </message>
    <message>
        <source>Eye-to-hand (camera fixed, target on the flange)</source>
        <translation>眼在手外（相机固定，标定板装在法兰上）</translation>
    </message>
    <message>
        <source>Setup</source>
        <translation>配置</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>浏览…</translation>
    </message>
    <message>
        <source>Robot poses (base_T_gripper)</source>
        <translation>机器人位姿 (base_T_gripper)</translation>
    </message>
    <message>
        <source>Target poses (camera_T_target CSV)</source>
        <translation>标定板位姿（camera_T_target CSV）</translation>
    </message>
    <message>
        <source>Images (list file)</source>
        <translation>图像（列表文件）</translation>
    </message>
    <message>
        <source>3-D features (CSV)</source>
        <translation>三维特征 (CSV)</translation>
    </message>
    <message>
        <source>Observations</source>
        <translation>观测</translation>
    </message>
    <message>
        <source>Observation file</source>
        <translation>观测文件</translation>
    </message>
    <message>
        <source>KIND:ROWSxCOLS:PITCH_MM with KIND circles, acircles, modified, chessboard or charuco</source>
        <translation>KIND:ROWSxCOLS:PITCH_MM，其中 KIND 为 circles、acircles、modified、chessboard 或 charuco</translation>
    </message>
    <message>
        <source>Grid (images)</source>
        <translation>标定板网格（图像）</translation>
    </message>
    <message>
        <source>fx,fy,cx,cy[,k1,k2,p1,p2,k3] or a YAML file; empty: calibrate</source>
        <translation>fx,fy,cx,cy[,k1,k2,p1,p2,k3] 或 YAML 文件；留空：进行标定</translation>
    </message>
    <message>
        <source>Intrinsics (images)</source>
        <translation>内参（图像）</translation>
    </message>
    <message>
        <source>quat/abb: qw,qx,qy,qz; kuka: Rz(A) Ry(B) Rx(C); rpy (fanuc, yaskawa): Rz(R) Ry(P) Rx(W); ur: metres and rotation vector; matrix: m00..m33</source>
        <translation>quat/abb：qw,qx,qy,qz；kuka：Rz(A) Ry(B) Rx(C)；rpy（fanuc、yaskawa）：Rz(R) Ry(P) Rx(W)；ur：米和旋转向量；matrix：m00..m33</translation>
    </message>
    <message>
        <source>Robot convention</source>
        <translation>机器人位姿约定</translation>
    </message>
    <message>
        <source>First pose</source>
        <translation>第一个位姿</translation>
    </message>
    <message>
        <source>Calibrate</source>
        <translation>标定</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Save JSON…</source>
        <translation>保存 JSON…</translation>
    </message>
    <message>
        <source>Export frames…</source>
        <translation>导出坐标系…</translation>
    </message>
    <message>
        <source>Pose</source>
        <translation>位姿</translation>
    </message>
    <message>
        <source>Rotation (deg)</source>
        <translation>旋转 (deg)</translation>
    </message>
    <message>
        <source>Translation (mm)</source>
        <translation>平移 (mm)</translation>
    </message>
    <message>
        <source>Normalised</source>
        <translation>已归一化</translation>
    </message>
    <message>
        <source>Outlier</source>
        <translation>离群点</translation>
    </message>
    <message>
        <source>Save the hand-eye result</source>
        <translation>保存手眼标定结果</translation>
    </message>
    <message>
        <source>JSON (*.json)</source>
        <translation>JSON (*.json)</translation>
    </message>
    <message>
        <source>Export prefix (writes .yaml and vendor files)</source>
        <translation>导出前缀（写出 .yaml 和厂商文件）</translation>
    </message>
    <message>
        <source>Robot poses</source>
        <translation>机器人位姿</translation>
    </message>
    <message>
        <source>CSV (*.csv *.txt)</source>
        <translation>CSV (*.csv *.txt)</translation>
    </message>
    <message>
        <source>(no robot file)</source>
        <translation>（无机器人文件）</translation>
    </message>
    <message>
        <source>%1 poses read as %2. Pose 1 (line %3): position (%4, %5, %6) mm; flange z axis in the base (%7, %8, %9); quaternion (%10, %11, %12, %13); W, P, R (%14, %15, %16) deg.</source>
        <translation>已按 %2 读取 %1 个位姿。位姿 1（第 %3 行）：位置 (%4, %5, %6) mm；法兰 z 轴在基坐标系中为 (%7, %8, %9)；四元数 (%10, %11, %12, %13)；W, P, R (%14, %15, %16) deg。</translation>
    </message>
    <message>
        <source>Calibrating…</source>
        <translation>正在标定…</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>已取消。</translation>
    </message>
    <message>
        <source>Not calibrated: %1</source>
        <translation>未标定：%1</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt; = translation (%2, %3, %4) mm, rotation %5 deg. Method %6. Residual RMS %7 deg, %8 mm over %9 poses, %10 outliers.&lt;br&gt;One sigma: translation (%11, %12, %13) mm, rotation (%14, %15, %16) deg.</source>
        <translation>&lt;b&gt;%1&lt;/b&gt; = 平移 (%2, %3, %4) mm，旋转 %5 deg。方法 %6。残差 RMS %7 deg、%8 mm，共 %9 个位姿，%10 个离群点。&lt;br&gt;一倍标准差：平移 (%11, %12, %13) mm，旋转 (%14, %15, %16) deg。</translation>
    </message>
    <message>
        <source>&lt;br&gt;Reprojection RMS %1 px.</source>
        <translation>&lt;br&gt;重投影 RMS %1 px。</translation>
    </message>
    <message>
        <source>&lt;br&gt;3-D point RMS %1 mm.</source>
        <translation>&lt;br&gt;三维点 RMS %1 mm。</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>是</translation>
    </message>
    <message>
        <source>no</source>
        <translation>否</translation>
    </message>
    <message>
        <source>base (large), flange poses and camera at each pose (small), target</source>
        <translation>基坐标系（大）、各位姿下的法兰和相机（小）、标定板</translation>
    </message>
    <message>
        <source>base (large), flange poses and target at each pose (small), camera</source>
        <translation>基坐标系（大）、各位姿下的法兰和标定板（小）、相机</translation>
    </message>
    <message>
        <source>KUKA (X, Y, Z, A, B, C)</source>
        <translation>KUKA（X, Y, Z, A, B, C）</translation>
    </message>
    <message>
        <source>Fanuc, Yaskawa (X, Y, Z, W, P, R)</source>
        <translation>发那科、安川（X, Y, Z, W, P, R）</translation>
    </message>
    <message>
        <source>ABB (X, Y, Z, q1, q2, q3, q4)</source>
        <translation>ABB（X, Y, Z, q1, q2, q3, q4）</translation>
    </message>
    <message>
        <source>UR (X, Y, Z, RX, RY, RZ as in p[…])</source>
        <translation>UR（X, Y, Z, RX, RY, RZ，同 p[…]）</translation>
    </message>
    <message>
        <source>Skip images without the target</source>
        <translation>跳过未检测到标定板的图像</translation>
    </message>
    <message>
        <source>Leave out the images in which the target is not found instead of stopping</source>
        <translation>略过找不到标定板的图像，而不是停止</translation>
    </message>
    <message>
        <source>For the robot</source>
        <translation>用于机器人</translation>
    </message>
    <message>
        <source>KUKA: R = Rz(A) Ry(B) Rx(C); Fanuc, Yaskawa: R = Rz(R) Ry(P) Rx(W); ABB: quaternion, q1 the scalar part; UR: metres and rotation vector in radians. Select cells and press Ctrl+C to copy them.</source>
        <translation>KUKA：R = Rz(A) Ry(B) Rx(C)；发那科、安川：R = Rz(R) Ry(P) Rx(W)；ABB：四元数，q1 为标量部分；UR：米和旋转向量（弧度）。选中单元格并按 Ctrl+C 复制。</translation>
    </message>
    <message>
        <source>The inputs changed: press Calibrate for a new result.</source>
        <translation>输入已更改：请点击“标定”以获得新结果。</translation>
    </message>
    <message>
        <source>the inputs changed during the run; press Calibrate again.</source>
        <translation>运行期间输入已更改；请再次点击“标定”。</translation>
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
        <translation>变换</translation>
    </message>
    <message>
        <source>Tool %1</source>
        <translation>工具 %1</translation>
    </message>
    <message>
        <source>Frame %1</source>
        <translation>坐标系 %1</translation>
    </message>
</context>
<context>
    <name>wb::HistogramWidget</name>
    <message>
        <source>no data</source>
        <translation>无数据</translation>
    </message>
    <message numerus="yes">
        <source>%1 point(s) beyond ±%2 mm</source>
        <translation>
            <numerusform>超出 ±%2 mm 的点：%1 个</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>wb::InspectionPage</name>
    <message>
        <source>The cross-section of the current slice appears here.</source>
        <translation>当前切片的截面显示在此处。</translation>
    </message>
    <message>
        <source>h, b and the throat along the weld appear here.</source>
        <translation>沿焊缝的 h、b 和焊喉厚度显示在此处。</translation>
    </message>
    <message>
        <source>Inspecting: %1…</source>
        <translation>正在检测：%1…</translation>
    </message>
    <message>
        <source>Inspection</source>
        <translation>检测</translation>
    </message>
    <message>
        <source>Open scan…</source>
        <translation>打开扫描…</translation>
    </message>
    <message>
        <source>(no scan)</source>
        <translation>（无扫描）</translation>
    </message>
    <message>
        <source>Seed 002 pipeline (for comparison)</source>
        <translation type="vanished">seed 002 流程（用于对比）</translation>
    </message>
    <message>
        <source>Default (no hand-set ranges)</source>
        <translation type="vanished">默认（无手工设定范围）</translation>
    </message>
    <message>
        <source>not given</source>
        <translation>未给定</translation>
    </message>
    <message>
        <source>Standard</source>
        <translation>标准</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>运行</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Export HTML…</source>
        <translation>导出 HTML…</translation>
    </message>
    <message>
        <source>Export PDF…</source>
        <translation>导出 PDF…</translation>
    </message>
    <message>
        <source>This slice</source>
        <translation>此切片</translation>
    </message>
    <message>
        <source>Position s</source>
        <translation>位置 s</translation>
    </message>
    <message>
        <source>Leg height h</source>
        <translation>焊脚高度 h</translation>
    </message>
    <message>
        <source>Leg width b</source>
        <translation>焊脚宽度 b</translation>
    </message>
    <message>
        <source>Throat a</source>
        <translation>焊喉厚度 a</translation>
    </message>
    <message>
        <source>Convexity</source>
        <translation>凸度</translation>
    </message>
    <message>
        <source>Face width</source>
        <translation>焊缝宽度</translation>
    </message>
    <message>
        <source>Toe angles (base / rib)</source>
        <translation>焊趾角（底板 / 肋板）</translation>
    </message>
    <message>
        <source>Area</source>
        <translation>面积</translation>
    </message>
    <message>
        <source>Asymmetry |h − b|</source>
        <translation>不对称度 |h − b|</translation>
    </message>
    <message>
        <source>Points</source>
        <translation>点数</translation>
    </message>
    <message>
        <source>Verdict of this slice</source>
        <translation>此切片的判定</translation>
    </message>
    <message>
        <source>Slice</source>
        <translation>切片</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>判定</translation>
    </message>
    <message>
        <source>Export the HTML report</source>
        <translation>导出 HTML 报告</translation>
    </message>
    <message>
        <source>HTML report (*.html)</source>
        <translation>HTML 报告 (*.html)</translation>
    </message>
    <message>
        <source>Report written to %1.</source>
        <translation>报告已写入 %1。</translation>
    </message>
    <message>
        <source>Export the PDF report</source>
        <translation>导出 PDF 报告</translation>
    </message>
    <message>
        <source>PDF report (*.pdf)</source>
        <translation>PDF 报告 (*.pdf)</translation>
    </message>
    <message>
        <source>Open a scan of a T-joint and press Run.</source>
        <translation>请打开 T 形接头的扫描，然后点击“运行”。</translation>
    </message>
    <message>
        <source>%1 — %2 points</source>
        <translation>%1 — %2 个点</translation>
    </message>
    <message>
        <source>%1: the scan is under 5 units across, probably in metres; the inspection expects millimetres.</source>
        <translation>%1：扫描跨度不足 5 个单位，可能以米为单位；检测需要毫米。</translation>
    </message>
    <message>
        <source>Press Run to inspect %1.</source>
        <translation>点击“运行”以检测 %1。</translation>
    </message>
    <message>
        <source>Open a T-joint scan</source>
        <translation>打开 T 形接头扫描</translation>
    </message>
    <message>
        <source>Point clouds (%1)</source>
        <translation>点云 (%1)</translation>
    </message>
    <message>
        <source>Reading %1…</source>
        <translation>正在读取 %1…</translation>
    </message>
    <message>
        <source>No scan: open a scan of a T-joint first.</source>
        <translation>无扫描：请先打开 T 形接头的扫描。</translation>
    </message>
    <message>
        <source>Inspecting %1…</source>
        <translation>正在检测 %1…</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>已取消。</translation>
    </message>
    <message>
        <source>Cancelled; the last result stays.</source>
        <translation>已取消；保留上次结果。</translation>
    </message>
    <message>
        <source>Not measured: %1</source>
        <translation>未测量：%1</translation>
    </message>
    <message>
        <source>%1: %2 of %3 slices measured along %4 mm of weld in %5 ms.</source>
        <translation type="vanished">%1：沿 %4 mm 焊缝测量了 %3 个切片中的 %2 个，用时 %5 ms。</translation>
    </message>
    <message>
        <source>not graded</source>
        <translation>未评级</translation>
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
        <translation>焊接角度 %1（由两个板平面求得）。平均 h %2 mm，b %3 mm，焊喉厚度 %4 mm。</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>Level %1 required: %2</source>
        <translation>要求质量等级 %1：%2</translation>
    </message>
    <message>
        <source>%1, every level&apos;s verdict and its reasons below.</source>
        <translation>%1，各等级的判定及原因见下方。</translation>
    </message>
    <message>
        <source>s = %1 of %2 mm (slice %3 of %4)</source>
        <translation>s = %1 / %2 mm（第 %3 / %4 个切片）</translation>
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
        <translation>未测量</translation>
    </message>
    <message>
        <source>The seed 002 pipeline finds only the toes, not the weld face.</source>
        <translation>seed 002 流程只能找到焊趾，找不到焊缝表面。</translation>
    </message>
    <message>
        <source>not measured: %1</source>
        <translation>未测量：%1</translation>
    </message>
    <message>
        <source>root line</source>
        <translation>根部线</translation>
    </message>
    <message>
        <source>%1: %2 of %3 slices measured along %4 mm of weld in %5 ms (the inspection itself %6 ms).</source>
        <translation>%1：沿 %4 mm 焊缝测量了 %3 个切片中的 %2 个，用时 %5 ms（其中检测本身 %6 ms）。</translation>
    </message>
    <message>
        <source>Save as job…</source>
        <translation>另存为作业…</translation>
    </message>
    <message>
        <source>These settings as a production job: weldbench-cli run-job or watch inspects every scan of a station with them and records the results</source>
        <translation>将这些设置保存为生产作业：weldbench-cli run-job 或 watch 用它们检测工位的每个扫描并记录结果</translation>
    </message>
    <message>
        <source>Save as job</source>
        <translation>另存为作业</translation>
    </message>
    <message>
        <source>e.g. bracket-T6</source>
        <translation>例如 bracket-T6</translation>
    </message>
    <message>
        <source>An SQLite file (relative to the job) or a postgresql:// connection string</source>
        <translation>SQLite 文件（相对于作业）或 postgresql:// 连接字符串</translation>
    </message>
    <message>
        <source>Part type:</source>
        <translation>零件类型：</translation>
    </message>
    <message>
        <source>Station:</source>
        <translation>工位：</translation>
    </message>
    <message>
        <source>Database:</source>
        <translation>数据库：</translation>
    </message>
    <message>
        <source>Save the job</source>
        <translation>保存作业</translation>
    </message>
    <message>
        <source>Jobs (*.json)</source>
        <translation>作业 (*.json)</translation>
    </message>
    <message>
        <source>Job written to %1: weldbench-cli run-job %2 SCAN… or watch %2 --folder IN/</source>
        <translation>作业已写入 %1：weldbench-cli run-job %2 SCAN… 或 watch %2 --folder IN/</translation>
    </message>
</context>
<context>
    <name>wb::LayerTree</name>
    <message>
        <source>Rename layer %1 to %2</source>
        <translation>将图层 %1 重命名为 %2</translation>
    </message>
    <message>
        <source>Run recipe %1</source>
        <translation>运行配方 %1</translation>
    </message>
    <message>
        <source>The scan as loaded</source>
        <translation>加载时的扫描</translation>
    </message>
    <message>
        <source>Recipe: %1</source>
        <translation>配方：%1</translation>
    </message>
    <message>
        <source>Layer</source>
        <translation>图层</translation>
    </message>
    <message>
        <source>Points</source>
        <translation>点数</translation>
    </message>
    <message>
        <source>Stage preview</source>
        <translation>步骤预览</translation>
    </message>
    <message>
        <source>Height</source>
        <translation>高度</translation>
    </message>
    <message>
        <source>Single colour</source>
        <translation>单一颜色</translation>
    </message>
    <message>
        <source>How the selected layer&apos;s points are coloured</source>
        <translation>所选图层的点的着色方式</translation>
    </message>
    <message>
        <source>The single colour of the selected layer</source>
        <translation>所选图层的单一颜色</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source>Point size of the selected layer</source>
        <translation>所选图层的点大小</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>删除</translation>
    </message>
    <message>
        <source>Deletes the selected layer (Ctrl+Z brings it back); the scan stays.</source>
        <translation>删除所选图层（Ctrl+Z 可恢复）；扫描保持不变。</translation>
    </message>
    <message>
        <source>Save layer as cloud…</source>
        <translation>将图层另存为点云…</translation>
    </message>
    <message>
        <source>Writes the layer&apos;s points with the scan&apos;s fields as a PCD or PLY file</source>
        <translation>将图层的点连同扫描的字段写入 PCD 或 PLY 文件</translation>
    </message>
    <message>
        <source>Delete layer</source>
        <translation>删除图层</translation>
    </message>
</context>
<context>
    <name>wb::MainWindow</name>
    <message>
        <source>Point clouds (%1);;All files (*)</source>
        <translation>点云 (%1);;所有文件 (*)</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>打开(&amp;O)…</translation>
    </message>
    <message>
        <source>Open &amp;sample</source>
        <translation>打开示例(&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Recent files</source>
        <translation>最近的文件(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <source>&amp;Fit</source>
        <translation>适应窗口(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Top</source>
        <translation>俯视(&amp;T)</translation>
    </message>
    <message>
        <source>F&amp;ront</source>
        <translation>前视(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Side</source>
        <translation>侧视(&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Isometric</source>
        <translation>等轴测(&amp;I)</translation>
    </message>
    <message>
        <source>&amp;Settings</source>
        <translation>设置(&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>语言(&amp;L)</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <source>&amp;About WeldBench</source>
        <translation>关于 WeldBench(&amp;A)</translation>
    </message>
    <message>
        <source>Scan</source>
        <translation>扫描</translation>
    </message>
    <message>
        <source>File:</source>
        <translation>文件：</translation>
    </message>
    <message>
        <source>Points:</source>
        <translation>点数：</translation>
    </message>
    <message>
        <source>Bounds (mm):</source>
        <translation>范围 (mm)：</translation>
    </message>
    <message>
        <source>Size (mm):</source>
        <translation>尺寸 (mm)：</translation>
    </message>
    <message>
        <source>Dropped:</source>
        <translation>已丢弃：</translation>
    </message>
    <message>
        <source>Scale ×1000</source>
        <translation>放大 ×1000</translation>
    </message>
    <message>
        <source>Keep as is</source>
        <translation>保持不变</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Stop loading</source>
        <translation>停止加载</translation>
    </message>
    <message>
        <source>Open a scan (File &gt; Open…) or drop a file here.</source>
        <translation>打开扫描（文件 &gt; 打开…）或将文件拖放到此处。</translation>
    </message>
    <message>
        <source>No scan loaded</source>
        <translation>未加载扫描</translation>
    </message>
    <message>
        <source>%1 (scaled ×1000)</source>
        <translation>%1（已放大 ×1000）</translation>
    </message>
    <message>
        <source>1 point</source>
        <translation>1 个点</translation>
    </message>
    <message>
        <source>%1 points</source>
        <translation>%1 个点</translation>
    </message>
    <message>
        <source>no NaN/Inf points</source>
        <translation>无 NaN/Inf 点</translation>
    </message>
    <message>
        <source>%1 NaN/Inf points</source>
        <translation>%1 个 NaN/Inf 点</translation>
    </message>
    <message>
        <source>The scan is only %1 units across: it is probably in metres. Scale it by 1000 to millimetres?</source>
        <translation>该扫描的跨度只有 %1 个单位，可能以米为单位。是否放大 1000 倍换算为毫米？</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>（无）</translation>
    </message>
    <message>
        <source>&amp;Clear list</source>
        <translation>清除列表(&amp;C)</translation>
    </message>
    <message>
        <source>%1 — WeldBench</source>
        <translation>%1 — WeldBench</translation>
    </message>
    <message>
        <source>The translation for %1 is missing.</source>
        <translation>缺少%1的翻译。</translation>
    </message>
    <message>
        <source>The sample scan tjoint.pcd is not installed. Looked in:
%1</source>
        <translation>未安装示例扫描 tjoint.pcd。已查找：
%1</translation>
    </message>
    <message>
        <source>Open scan</source>
        <translation>打开扫描</translation>
    </message>
    <message>
        <source>About WeldBench</source>
        <translation>关于 WeldBench</translation>
    </message>
    <message>
        <source>&lt;h3&gt;WeldBench %1&lt;/h3&gt;&lt;p&gt;A calibration and inspection workbench for robotic welding cells.&lt;/p&gt;&lt;p&gt;Lengths in millimetres, angles in degrees.&lt;/p&gt;&lt;p&gt;Qt %2, VTK %3&lt;/p&gt;</source>
        <translation>&lt;h3&gt;WeldBench %1&lt;/h3&gt;&lt;p&gt;用于机器人焊接单元的标定与检测工作台。&lt;/p&gt;&lt;p&gt;长度单位为毫米，角度单位为度。&lt;/p&gt;&lt;p&gt;Qt %2，VTK %3&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Scaling %1 to millimetres…</source>
        <translation>正在将 %1 换算为毫米…</translation>
    </message>
    <message>
        <source>Loading %1…</source>
        <translation>正在加载 %1…</translation>
    </message>
    <message>
        <source>Loaded %1 in %2 s</source>
        <translation>已加载 %1，用时 %2 秒</translation>
    </message>
    <message>
        <source>Could not open %1: %2</source>
        <translation>无法打开 %1：%2</translation>
    </message>
    <message>
        <source>Could not open %1</source>
        <translation>无法打开 %1</translation>
    </message>
    <message>
        <source>Could not open %1.</source>
        <translation>无法打开 %1。</translation>
    </message>
    <message>
        <source>The scan shown before stays open.</source>
        <translation>之前显示的扫描保持打开。</translation>
    </message>
    <message>
        <source>Loading %1 cancelled</source>
        <translation>已取消加载 %1</translation>
    </message>
    <message>
        <source>Save recipe</source>
        <translation>保存配方</translation>
    </message>
    <message>
        <source>Recipes (*.json);;All files (*)</source>
        <translation>配方 (*.json);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Saved the recipe to %1</source>
        <translation>已将配方保存到 %1</translation>
    </message>
    <message>
        <source>Save &amp;recipe…</source>
        <translation>保存配方(&amp;R)…</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>编辑(&amp;E)</translation>
    </message>
    <message>
        <source>Workbench</source>
        <translation>工作台</translation>
    </message>
    <message>
        <source>&amp;Export robot program…</source>
        <translation>导出机器人程序(&amp;E)…</translation>
    </message>
    <message>
        <source>&amp;Hand-eye calibration…</source>
        <translation>手眼标定(&amp;H)…</translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation>工具(&amp;T)</translation>
    </message>
    <message>
        <source>Hand-eye calibration</source>
        <translation>手眼标定</translation>
    </message>
    <message>
        <source>&amp;Plan weld paths…</source>
        <translation>规划焊接路径(&amp;P)…</translation>
    </message>
    <message>
        <source>&amp;User frame from cone blocks…</source>
        <translation>由锥块建立用户坐标系(&amp;U)…</translation>
    </message>
    <message>
        <source>&amp;T-joint inspection…</source>
        <translation>T 形接头检测(&amp;T)…</translation>
    </message>
    <message>
        <source>Weld path planning</source>
        <translation>焊接路径规划</translation>
    </message>
    <message>
        <source>User frame from cone blocks</source>
        <translation>由锥块建立用户坐标系</translation>
    </message>
    <message>
        <source>T-joint inspection</source>
        <translation>T 形接头检测</translation>
    </message>
    <message>
        <source>Pipe &amp;intersection…</source>
        <translation>管道相贯线(&amp;I)…</translation>
    </message>
    <message>
        <source>&amp;Groove planning…</source>
        <translation>坡口规划(&amp;G)…</translation>
    </message>
    <message>
        <source>&amp;Mouse and keys…</source>
        <translation>鼠标和按键(&amp;M)…</translation>
    </message>
    <message>
        <source>&amp;Quick start</source>
        <translation>快速入门(&amp;Q)</translation>
    </message>
    <message>
        <source>Opens the README: %1</source>
        <translation>打开 README：%1</translation>
    </message>
    <message>
        <source>The README is not installed. Looked in:
%1</source>
        <translation>README 未安装。已查找：
%1</translation>
    </message>
    <message>
        <source>Left drag</source>
        <translation>左键拖动</translation>
    </message>
    <message>
        <source>Rotate</source>
        <translation>旋转</translation>
    </message>
    <message>
        <source>Shift + left drag, or middle drag</source>
        <translation>Shift + 左键拖动，或中键拖动</translation>
    </message>
    <message>
        <source>Pan</source>
        <translation>平移</translation>
    </message>
    <message>
        <source>Right drag, or the wheel</source>
        <translation>右键拖动，或滚轮</translation>
    </message>
    <message>
        <source>Zoom</source>
        <translation>缩放</translation>
    </message>
    <message>
        <source>Ctrl + left drag</source>
        <translation>Ctrl + 左键拖动</translation>
    </message>
    <message>
        <source>Roll about the viewing direction</source>
        <translation>绕视线方向滚转</translation>
    </message>
    <message>
        <source>Ctrl + Shift + left drag</source>
        <translation>Ctrl + Shift + 左键拖动</translation>
    </message>
    <message>
        <source>Click a point</source>
        <translation>单击一个点</translation>
    </message>
    <message>
        <source>Its coordinates; a second click adds the distance</source>
        <translation>显示其坐标；再单击一个点显示距离</translation>
    </message>
    <message>
        <source>Esc</source>
        <translation>Esc</translation>
    </message>
    <message>
        <source>Clears the picked points</source>
        <translation>清除已选的点</translation>
    </message>
    <message>
        <source>In the 3-D view</source>
        <translation>在三维视图中</translation>
    </message>
    <message>
        <source>Shortcuts</source>
        <translation>快捷键</translation>
    </message>
    <message>
        <source> or </source>
        <translation> 或 </translation>
    </message>
    <message>
        <source>Mouse and keys</source>
        <translation>鼠标和按键</translation>
    </message>
    <message>
        <source>&amp;Match to CAD…</source>
        <translation>匹配 CAD(&amp;M)…</translation>
    </message>
    <message>
        <source>Save &amp;layer as cloud…</source>
        <translation>将图层另存为点云(&amp;L)…</translation>
    </message>
    <message>
        <source>Writes the selected layer&apos;s points with the scan&apos;s fields as a PCD or PLY file</source>
        <translation>将所选图层的点连同扫描的字段写入 PCD 或 PLY 文件</translation>
    </message>
    <message>
        <source>%1 not opened; the layers of %2 stay.</source>
        <translation>未打开 %1；%2 的图层保持不变。</translation>
    </message>
    <message>
        <source>Open %1 and drop the 1 layer of %2?</source>
        <translation>打开 %1 并丢弃 %2 的 1 个图层？</translation>
    </message>
    <message>
        <source>Open %1 and drop the %2 layers of %3?</source>
        <translation>打开 %1 并丢弃 %3 的 %2 个图层？</translation>
    </message>
    <message>
        <source>Open another scan</source>
        <translation>打开另一个扫描</translation>
    </message>
    <message>
        <source>Applied stages and recipe results are not kept with the new scan. Save them first (File &gt; Save layer as cloud…, or a session) to keep them.</source>
        <translation>应用的步骤和配方结果不会随新扫描保留。如需保留，请先保存（文件 &gt; 将图层另存为点云…，或保存会话）。</translation>
    </message>
    <message>
        <source>&amp;Find weld seam in image…</source>
        <translation>在图像中查找焊缝(&amp;F)…</translation>
    </message>
    <message>
        <source>The segmentation network on a camera image: the weld&apos;s mask, its skeleton and, with the frame&apos;s cloud, the seam&apos;s 3-D points</source>
        <translation>在相机图像上运行分割网络：焊缝的掩膜、其骨架，以及（有该帧的点云时）焊缝的三维点</translation>
    </message>
    <message>
        <source>Find weld seam in image</source>
        <translation>在图像中查找焊缝</translation>
    </message>
    <message>
        <source>Open frame</source>
        <translation>打开帧</translation>
    </message>
    <message>
        <source>Frames and stereo pairs (*.png *.pcd *.yaml *.tif *.tiff);;All files (*)</source>
        <translation>帧和立体图像对 (*.png *.pcd *.yaml *.tif *.tiff);;所有文件 (*)</translation>
    </message>
    <message>
        <source>The frame&apos;s image</source>
        <translation>帧的图像</translation>
    </message>
    <message>
        <source>Images (*.png *.tif *.tiff *.jpg *.bmp);;All files (*)</source>
        <translation>图像 (*.png *.tif *.tiff *.jpg *.bmp);;所有文件 (*)</translation>
    </message>
    <message>
        <source>The frame&apos;s organised cloud or depth image</source>
        <translation>帧的有序点云或深度图</translation>
    </message>
    <message>
        <source>Organised clouds and depth images (*.pcd *.png *.tif *.tiff);;All files (*)</source>
        <translation>有序点云和深度图 (*.pcd *.png *.tif *.tiff);;所有文件 (*)</translation>
    </message>
    <message>
        <source>The frame&apos;s intrinsics</source>
        <translation>帧的内参</translation>
    </message>
    <message>
        <source>Intrinsics (*.yaml *.yml *.xml *.json);;All files (*)</source>
        <translation>内参 (*.yaml *.yml *.xml *.json);;所有文件 (*)</translation>
    </message>
    <message>
        <source>%1 not opened: a part of the frame was not found by name (NAME.png, NAME.pcd or NAME_depth.png, NAME.yaml) and none was chosen.</source>
        <translation>未打开 %1：未能按名称找到帧的某个部分（NAME.png、NAME.pcd 或 NAME_depth.png、NAME.yaml），且未选择任何文件。</translation>
    </message>
    <message>
        <source>P&amp;roduction records…</source>
        <translation>生产记录(&amp;R)…</translation>
    </message>
    <message>
        <source>Control charts of the inspections a production job recorded: trends, run rules and capability</source>
        <translation>生产作业所记录检测的控制图：趋势、判异规则与过程能力</translation>
    </message>
    <message>
        <source>Production records</source>
        <translation>生产记录</translation>
    </message>
    <message>
        <source>S&amp;eam from images…</source>
        <translation>从图像提取焊缝(&amp;E)…</translation>
    </message>
    <message>
        <source>The seam of a camera frame: edges and edge chains in the image, lifted to 3-D through the frame&apos;s organised cloud, and the B-spline through them</source>
        <translation>相机帧中的焊缝：图像中的边缘与边缘链，经该帧的有序点云提升到三维，并拟合 B 样条</translation>
    </message>
    <message>
        <source>Seam from images</source>
        <translation>从图像提取焊缝</translation>
    </message>
    <message>
        <source>Save &amp;job…</source>
        <translation>保存作业(&amp;J)…</translation>
    </message>
    <message>
        <source>The T-joint inspection&apos;s settings and this recipe as a production job for weldbench-cli run-job and watch</source>
        <translation>将 T 形接头检测的设置和此配方保存为 weldbench-cli run-job 与 watch 的生产作业</translation>
    </message>
</context>
<context>
    <name>wb::Params</name>
    <message>
        <source>Normals</source>
        <translation>法向量</translation>
    </message>
    <message>
        <source>Estimates a surface normal at every point, oriented towards the viewpoint.</source>
        <translation>估计每个点的表面法向量，并使其朝向视点。</translation>
    </message>
    <message>
        <source>Neighbours</source>
        <translation>邻点数</translation>
    </message>
    <message>
        <source>How many nearest neighbours each normal is fitted to (when radius is 0).</source>
        <translation>每个法向量拟合所用的最近邻点数（半径为 0 时）。</translation>
    </message>
    <message>
        <source>Radius</source>
        <translation>半径</translation>
    </message>
    <message>
        <source>When above 0, fit each normal to every neighbour within this distance.</source>
        <translation>大于 0 时，用此距离内的所有邻点拟合法向量。</translation>
    </message>
    <message>
        <source>Viewpoint</source>
        <translation>视点</translation>
    </message>
    <message>
        <source>Normals are flipped to face this point (the camera; the origin of a scan).</source>
        <translation>法向量翻转为朝向此点（相机；扫描的原点）。</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>方法</translation>
    </message>
    <message>
        <source>fast: our parallel loop, cancellable; pcl: pcl::NormalEstimationOMP (for comparison).</source>
        <translation>fast：我们的并行循环，可取消；pcl：pcl::NormalEstimationOMP（用于对比）。</translation>
    </message>
    <message>
        <source>Crop box</source>
        <translation>裁剪框</translation>
    </message>
    <message>
        <source>Keeps the points inside an oriented box.</source>
        <translation>保留定向框内的点。</translation>
    </message>
    <message>
        <source>Box minimum</source>
        <translation>框最小角点</translation>
    </message>
    <message>
        <source>Lower corner of the box, in the box&apos;s frame.</source>
        <translation>框的下角点，在框坐标系中。</translation>
    </message>
    <message>
        <source>Box maximum</source>
        <translation>框最大角点</translation>
    </message>
    <message>
        <source>Upper corner of the box, in the box&apos;s frame.</source>
        <translation>框的上角点，在框坐标系中。</translation>
    </message>
    <message>
        <source>Box pose</source>
        <translation>框位姿</translation>
    </message>
    <message>
        <source>The box&apos;s frame in cloud coordinates (cloud_T_box, 4x4 row-major, rigid).</source>
        <translation>框坐标系在点云坐标中的位姿（cloud_T_box，4x4 行优先，刚体）。</translation>
    </message>
    <message>
        <source>Keep outside</source>
        <translation>保留外部</translation>
    </message>
    <message>
        <source>Keep the points outside the box instead of inside.</source>
        <translation>保留框外的点，而不是框内的点。</translation>
    </message>
    <message>
        <source>Pass-through</source>
        <translation>直通滤波</translation>
    </message>
    <message>
        <source>Keeps the points whose field value lies between the limits.</source>
        <translation>保留字段值位于上下限之间的点。</translation>
    </message>
    <message>
        <source>Field</source>
        <translation>字段</translation>
    </message>
    <message>
        <source>The field to cut: x, y, z, intensity, r, g, b or normal_x/y/z.</source>
        <translation type="vanished">要截取的字段：x、y、z、intensity、r、g、b 或 normal_x/y/z。</translation>
    </message>
    <message>
        <source>Minimum</source>
        <translation>最小值</translation>
    </message>
    <message>
        <source>Lower limit (inclusive), in the field&apos;s unit.</source>
        <translation>下限（含），使用该字段的单位。</translation>
    </message>
    <message>
        <source>Maximum</source>
        <translation>最大值</translation>
    </message>
    <message>
        <source>Upper limit (inclusive), in the field&apos;s unit.</source>
        <translation>上限（含），使用该字段的单位。</translation>
    </message>
    <message>
        <source>Keep the points outside the limits instead of inside.</source>
        <translation>保留上下限之外的点，而不是之内的点。</translation>
    </message>
    <message>
        <source>Radius outlier removal</source>
        <translation>半径离群点去除</translation>
    </message>
    <message>
        <source>Removes points with too few neighbours within a radius.</source>
        <translation>去除半径内邻点过少的点。</translation>
    </message>
    <message>
        <source>Neighbours are counted within this distance.</source>
        <translation>在此距离内统计邻点。</translation>
    </message>
    <message>
        <source>Minimum neighbours</source>
        <translation>最少邻点数</translation>
    </message>
    <message>
        <source>A point with fewer other points within the radius is removed.</source>
        <translation>半径内其他点少于此数的点将被去除。</translation>
    </message>
    <message>
        <source>fast: parallel neighbour search; pcl: pcl::RadiusOutlierRemoval (for comparison).</source>
        <translation>fast：并行邻域搜索；pcl：pcl::RadiusOutlierRemoval（用于对比）。</translation>
    </message>
    <message>
        <source>Statistical outlier removal</source>
        <translation>统计离群点去除</translation>
    </message>
    <message>
        <source>Removes points whose mean distance to their k nearest neighbours is unusually large.</source>
        <translation>去除到其 k 个最近邻点的平均距离异常大的点。</translation>
    </message>
    <message>
        <source>How many nearest neighbours each point&apos;s mean distance is taken over.</source>
        <translation>计算每个点平均距离所用的最近邻点数。</translation>
    </message>
    <message>
        <source>Standard deviations</source>
        <translation>标准差倍数</translation>
    </message>
    <message>
        <source>A point is removed when its mean distance exceeds the mean of all by this many standard deviations.</source>
        <translation>当某点的平均距离超过全体平均值达此倍数的标准差时，该点被去除。</translation>
    </message>
    <message>
        <source>fast: parallel neighbour search; pcl: pcl::StatisticalOutlierRemoval (for comparison).</source>
        <translation>fast：并行邻域搜索；pcl：pcl::StatisticalOutlierRemoval（用于对比）。</translation>
    </message>
    <message>
        <source>Voxel grid</source>
        <translation>体素网格</translation>
    </message>
    <message>
        <source>Replaces the points in each cubic voxel by their centroid.</source>
        <translation>用每个立方体素内点的质心代替这些点。</translation>
    </message>
    <message>
        <source>Voxel size</source>
        <translation>体素大小</translation>
    </message>
    <message>
        <source>Edge length of the cubic voxels.</source>
        <translation>立方体素的边长。</translation>
    </message>
    <message>
        <source>Minimum points per voxel</source>
        <translation>每体素最少点数</translation>
    </message>
    <message>
        <source>Voxels holding fewer points are dropped.</source>
        <translation>点数更少的体素将被丢弃。</translation>
    </message>
    <message>
        <source>fast: a hash of occupied voxels; pcl: pcl::VoxelGrid (for comparison). Same voxels.</source>
        <translation>fast：已占用体素的哈希表；pcl：pcl::VoxelGrid（用于对比）。体素相同。</translation>
    </message>
    <message>
        <source>RANSAC plane</source>
        <translation>RANSAC 平面</translation>
    </message>
    <message>
        <source>Finds the dominant plane and keeps its inliers or the other points.</source>
        <translation>寻找主平面，保留其内点或其余的点。</translation>
    </message>
    <message>
        <source>Distance threshold</source>
        <translation>距离阈值</translation>
    </message>
    <message>
        <source>Points this close to the plane are its inliers.</source>
        <translation type="vanished">与平面距离在此范围内的点为其内点。</translation>
    </message>
    <message>
        <source>Maximum iterations</source>
        <translation>最大迭代次数</translation>
    </message>
    <message>
        <source>Upper limit on the plane hypotheses drawn (fewer when the plane is clear).</source>
        <translation type="vanished">抽取的平面假设数上限（平面明确时会更少）。</translation>
    </message>
    <message>
        <source>Keep</source>
        <translation>保留</translation>
    </message>
    <message>
        <source>inliers: keep the plane&apos;s points; outliers: remove the plane.</source>
        <translation type="vanished">inliers：保留平面上的点；outliers：去除平面。</translation>
    </message>
    <message>
        <source>fast: subset scoring, early stop and least-squares refinement; pcl: pcl::SACSegmentation as the papers use it (for comparison).</source>
        <translation>fast：子集评分、提前终止和最小二乘精化；pcl：论文中使用的 pcl::SACSegmentation（用于对比）。</translation>
    </message>
    <message>
        <source>Random seed</source>
        <translation>随机种子</translation>
    </message>
    <message>
        <source>Seed of the random sampling; the same seed gives the same plane.</source>
        <translation type="vanished">随机采样的种子；相同的种子得到相同的平面。</translation>
    </message>
    <message>
        <source>The plane&apos;s normal points towards this side (the camera), so distances are signed.</source>
        <translation>平面法向量指向这一侧（相机），因此距离带符号。</translation>
    </message>
    <message>
        <source>Robot program export</source>
        <translation>机器人程序导出</translation>
    </message>
    <message>
        <source>Writes a plan as a robot program with approach and retreat moves, arc on/off around arc welds and an arc spot at spot welds.</source>
        <translation>将规划写为机器人程序，包含接近与退出运动、电弧焊缝前后的起弧/熄弧以及点焊处的点焊指令。</translation>
    </message>
    <message>
        <source>Program name</source>
        <translation>程序名</translation>
    </message>
    <message>
        <source>Program name; empty = the output file name. Sanitised to the controller&apos;s rules (characters, length).</source>
        <translation>程序名；留空则使用输出文件名。会按控制器的规则（字符、长度）修正。</translation>
    </message>
    <message>
        <source>Approach distance</source>
        <translation>接近距离</translation>
    </message>
    <message>
        <source>Approach and retreat points lie this far from the first and last pose of each weld, along the tool&apos;s -Z.</source>
        <translation>接近点和退出点沿工具 -Z 方向，距每条焊缝首末位姿的距离。</translation>
    </message>
    <message>
        <source>Travel speed</source>
        <translation>移动速度</translation>
    </message>
    <message>
        <source>Speed of the linear approach and retreat moves.</source>
        <translation>直线接近与退出运动的速度。</translation>
    </message>
    <message>
        <source>Joint speed</source>
        <translation>关节速度</translation>
    </message>
    <message>
        <source>Speed of the joint moves to the approach points, in percent.</source>
        <translation>到接近点的关节运动速度，单位为百分比。</translation>
    </message>
    <message>
        <source>Spot time</source>
        <translation>点焊时间</translation>
    </message>
    <message>
        <source>Arc-on dwell of a spot weld.</source>
        <translation>点焊的起弧停留时间。</translation>
    </message>
    <message>
        <source>Weld blending</source>
        <translation>焊接过渡</translation>
    </message>
    <message>
        <source>Corner blending between the inner poses of an arc weld (ABB zone, KUKA C_DIS, UR blend radius; Fanuc CNT100, Yaskawa PL=1); 0 = stop at every pose.</source>
        <translation>电弧焊缝内部位姿之间的转角过渡（ABB zone、KUKA C_DIS、UR 过渡半径；Fanuc CNT100、Yaskawa PL=1）；0 表示在每个位姿停止。</translation>
    </message>
    <message>
        <source>Tool number</source>
        <translation>工具号</translation>
    </message>
    <message>
        <source>Fanuc UT / Yaskawa TOOL number that holds the plan&apos;s tool on the controller.</source>
        <translation>控制器中存放规划所用工具的 Fanuc UT / Yaskawa TOOL 编号。</translation>
    </message>
    <message>
        <source>User frame</source>
        <translation>用户坐标系</translation>
    </message>
    <message>
        <source>Fanuc UF / Yaskawa USER number that holds the plan&apos;s frame; 0 = write the poses in the robot base frame.</source>
        <translation>存放规划坐标系的 Fanuc UF / Yaskawa USER 编号；0 表示在机器人基坐标系中写出位姿。</translation>
    </message>
    <message>
        <source>Weld schedule</source>
        <translation>焊接规范</translation>
    </message>
    <message>
        <source>Fanuc Arc Start[n], Yaskawa ASF#/AEF#(n), ABB arcdata schedule.</source>
        <translation>Fanuc Arc Start[n]、Yaskawa ASF#/AEF#(n)、ABB arcdata 规范。</translation>
    </message>
    <message>
        <source>Arc output</source>
        <translation>起弧输出</translation>
    </message>
    <message>
        <source>Digital output that switches the arc in the KUKA ($OUT[n]) and UR (standard digital out n) programs.</source>
        <translation>在 KUKA（$OUT[n]）和 UR（standard digital out n）程序中控制电弧的数字输出。</translation>
    </message>
    <message>
        <source>KUKA S</source>
        <translation>KUKA S</translation>
    </message>
    <message>
        <source>KUKA Status of the PTP approach points (LIN ignores S and T).</source>
        <translation>PTP 接近点的 KUKA Status（LIN 忽略 S 和 T）。</translation>
    </message>
    <message>
        <source>KUKA T</source>
        <translation>KUKA T</translation>
    </message>
    <message>
        <source>KUKA Turn of the PTP approach points.</source>
        <translation>PTP 接近点的 KUKA Turn。</translation>
    </message>
    <message>
        <source>Fanuc CONFIG</source>
        <translation>Fanuc CONFIG</translation>
    </message>
    <message>
        <source>Fanuc configuration string of every position.</source>
        <translation>每个位置的 Fanuc 配置字符串。</translation>
    </message>
    <message>
        <source>Yaskawa RCONF</source>
        <translation>Yaskawa RCONF</translation>
    </message>
    <message>
        <source>Yaskawa ///RCONF values (0/1, comma separated).</source>
        <translation>Yaskawa ///RCONF 值（0/1，逗号分隔）。</translation>
    </message>
    <message>
        <source>Tool mass</source>
        <translation>工具质量</translation>
    </message>
    <message>
        <source>Torch mass in the ABB tooldata (centre of gravity half way to the TCP).</source>
        <translation>ABB tooldata 中的焊枪质量（重心位于到 TCP 的中点）。</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>日期</translation>
    </message>
    <message>
        <source>Date written into JBI and Fanuc headers, YYYY-MM-DD HH:MM; empty = now.</source>
        <translation>写入 JBI 和 Fanuc 文件头的日期，格式 YYYY-MM-DD HH:MM；留空表示当前时间。</translation>
    </message>
    <message>
        <source>Euclidean clusters</source>
        <translation>欧氏聚类</translation>
    </message>
    <message>
        <source>Splits the points into clusters separated by gaps and keeps the clusters of the given sizes.</source>
        <translation>将点按间隙分成若干聚类，并保留给定大小范围内的聚类。</translation>
    </message>
    <message>
        <source>Gap</source>
        <translation>间隙</translation>
    </message>
    <message>
        <source>Points closer than this belong to the same cluster.</source>
        <translation>距离小于此值的点属于同一聚类。</translation>
    </message>
    <message>
        <source>Minimum size</source>
        <translation>最少点数</translation>
    </message>
    <message>
        <source>Clusters with fewer points are dropped.</source>
        <translation>点数更少的聚类将被丢弃。</translation>
    </message>
    <message>
        <source>Maximum size</source>
        <translation>最多点数</translation>
    </message>
    <message>
        <source>Clusters with more points are dropped.</source>
        <translation>点数更多的聚类将被丢弃。</translation>
    </message>
    <message>
        <source>Region growing</source>
        <translation>区域生长</translation>
    </message>
    <message>
        <source>Splits the points into smooth surfaces (e.g. the plates of a joint).</source>
        <translation>将点分割为光滑曲面（例如接头的各块板）。</translation>
    </message>
    <message>
        <source>Neighbours each point is compared with (and normals are fitted to).</source>
        <translation>每个点比较（及拟合法向量）所用的邻点数。</translation>
    </message>
    <message>
        <source>Smoothness</source>
        <translation>平滑度</translation>
    </message>
    <message>
        <source>Largest angle between neighbouring normals within one region.</source>
        <translation>同一区域内相邻法向量之间的最大夹角。</translation>
    </message>
    <message>
        <source>Curvature</source>
        <translation>曲率</translation>
    </message>
    <message>
        <source>Points of higher curvature join a region but do not grow it further (PCL&apos;s curvature, at most 1/3; tested only when normals are estimated here).</source>
        <translation>曲率更高的点会加入区域，但不再使区域继续生长（PCL 的曲率，最大 1/3；仅在此处估计法向量时检查）。</translation>
    </message>
    <message>
        <source>Regions with fewer points are dropped.</source>
        <translation>点数更少的区域将被丢弃。</translation>
    </message>
    <message>
        <source>Regions with more points are dropped.</source>
        <translation>点数更多的区域将被丢弃。</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>种子</translation>
    </message>
    <message>
        <source>Random seed: the same seed gives the same scan.</source>
        <translation>随机种子：相同的种子得到相同的扫描。</translation>
    </message>
    <message>
        <source>Range noise</source>
        <translation>距离噪声</translation>
    </message>
    <message>
        <source>Standard deviation of the Gaussian noise along each viewing ray.</source>
        <translation>沿每条视线的高斯噪声标准差。</translation>
    </message>
    <message>
        <source>Outlier fraction</source>
        <translation>离群点比例</translation>
    </message>
    <message>
        <source>Fraction of the returns moved along their ray, in front of or behind the surface (a tenth of them far away).</source>
        <translation>沿射线移到表面前方或后方的回波比例（其中十分之一移得很远）。</translation>
    </message>
    <message>
        <source>Point spacing</source>
        <translation>点间距</translation>
    </message>
    <message>
        <source>Pixel footprint at the working distance (the papers&apos; scanners: 0.1-0.2 mm).</source>
        <translation>工作距离处的像素尺寸（论文中的扫描仪：0.1–0.2 mm）。</translation>
    </message>
    <message>
        <source>Working distance</source>
        <translation>工作距离</translation>
    </message>
    <message>
        <source>Distance from the camera to the point it looks at.</source>
        <translation>相机到其注视点的距离。</translation>
    </message>
    <message>
        <source>Field of view width</source>
        <translation>视场宽度</translation>
    </message>
    <message>
        <source>Width of the image at the working distance (along the image rows); 0 = fit the part.</source>
        <translation>工作距离处的图像宽度（沿图像行方向）；0 表示适应零件。</translation>
    </message>
    <message>
        <source>Field of view height</source>
        <translation>视场高度</translation>
    </message>
    <message>
        <source>Height of the image at the working distance (along the image columns); 0 = fit the part.</source>
        <translation>工作距离处的图像高度（沿图像列方向）；0 表示适应零件。</translation>
    </message>
    <message>
        <source>View tilt</source>
        <translation>视角倾角</translation>
    </message>
    <message>
        <source>Angle between the optical axis and the part&apos;s vertical.</source>
        <translation>光轴与零件竖直方向之间的夹角。</translation>
    </message>
    <message>
        <source>View azimuth</source>
        <translation>视角方位角</translation>
    </message>
    <message>
        <source>Direction (from the part&apos;s +x, about its +z) from which the tilted camera looks.</source>
        <translation>倾斜相机的观察方向（从零件的 +x 起，绕其 +z 轴）。</translation>
    </message>
    <message>
        <source>Table</source>
        <translation>工作台</translation>
    </message>
    <message>
        <source>A table plane below the part.</source>
        <translation>零件下方的工作台平面。</translation>
    </message>
    <message>
        <source>Table gap</source>
        <translation>工作台间隙</translation>
    </message>
    <message>
        <source>Gap between the part&apos;s underside and the table (a fixture, support blocks).</source>
        <translation>零件底面与工作台之间的间隙（夹具、支撑块）。</translation>
    </message>
    <message>
        <source>Random pose</source>
        <translation>随机位姿</translation>
    </message>
    <message>
        <source>Give the scan in the camera frame of a randomly rolled, slightly jittered camera instead of the part frame.</source>
        <translation>在随机滚转、轻微抖动的相机坐标系中给出扫描，而不是在零件坐标系中。</translation>
    </message>
    <message>
        <source>Incidence dropout</source>
        <translation>入射角丢点</translation>
    </message>
    <message>
        <source>Keep a return with probability cos(incidence)^power and none beyond the maximum incidence.</source>
        <translation>以 cos(入射角)^指数 的概率保留回波，超过最大入射角则不保留。</translation>
    </message>
    <message>
        <source>Dropout power</source>
        <translation>丢点指数</translation>
    </message>
    <message>
        <source>Exponent of cos(incidence) in the probability of keeping a return.</source>
        <translation>保留回波的概率中 cos(入射角) 的指数。</translation>
    </message>
    <message>
        <source>Maximum incidence</source>
        <translation>最大入射角</translation>
    </message>
    <message>
        <source>No return where the ray meets the surface more obliquely than this.</source>
        <translation>射线与表面的夹角比此值更倾斜时无回波。</translation>
    </message>
    <message>
        <source>Simulated scan</source>
        <translation>模拟扫描</translation>
    </message>
    <message>
        <source>A deterministic scan of an analytic part, seen from one camera, with its ground truth.</source>
        <translation>从单个相机看到的解析零件的确定性扫描，附带真值。</translation>
    </message>
    <message>
        <source>Blocks</source>
        <translation>块数</translation>
    </message>
    <message>
        <source>Number of cone blocks.</source>
        <translation>锥块数量。</translation>
    </message>
    <message>
        <source>Block radius</source>
        <translation>块半径</translation>
    </message>
    <message>
        <source>Radius of the cylindrical blocks.</source>
        <translation>圆柱块的半径。</translation>
    </message>
    <message>
        <source>Block height</source>
        <translation>块高度</translation>
    </message>
    <message>
        <source>Height of the blocks (bottom to the top face).</source>
        <translation>块的高度（底面到顶面）。</translation>
    </message>
    <message>
        <source>Cone half-angle</source>
        <translation>锥半角</translation>
    </message>
    <message>
        <source>Half of the cone&apos;s apex angle.</source>
        <translation>锥顶角的一半。</translation>
    </message>
    <message>
        <source>Cone depth</source>
        <translation>锥深度</translation>
    </message>
    <message>
        <source>Depth of the apex below the top face.</source>
        <translation>锥顶在顶面以下的深度。</translation>
    </message>
    <message>
        <source>Area width</source>
        <translation>区域宽度</translation>
    </message>
    <message>
        <source>Size along x of the area the seed places the blocks in.</source>
        <translation>由种子放置块的区域沿 x 的尺寸。</translation>
    </message>
    <message>
        <source>Area depth</source>
        <translation>区域深度</translation>
    </message>
    <message>
        <source>Size along y of the area the seed places the blocks in.</source>
        <translation>由种子放置块的区域沿 y 的尺寸。</translation>
    </message>
    <message>
        <source>Block positions</source>
        <translation>块位置</translation>
    </message>
    <message>
        <source>Block centres as x,y pairs separated by &apos;;&apos; (e.g. &apos;0,0;120,10;40,90&apos;); empty = chosen from the seed in the area, forming a scalene triangle.</source>
        <translation>块中心，为以 &apos;;&apos; 分隔的 x,y 对（例如 &apos;0,0;120,10;40,90&apos;）；留空则由种子在区域内选取，构成不等边三角形。</translation>
    </message>
    <message>
        <source>Upper bars</source>
        <translation>上层钢筋</translation>
    </message>
    <message>
        <source>Number of bars in the upper layer.</source>
        <translation>上层钢筋数量。</translation>
    </message>
    <message>
        <source>Lower bars</source>
        <translation>下层钢筋</translation>
    </message>
    <message>
        <source>Number of bars in the lower layer.</source>
        <translation>下层钢筋数量。</translation>
    </message>
    <message>
        <source>Upper bar diameter</source>
        <translation>上层钢筋直径</translation>
    </message>
    <message>
        <source>Diameter of the upper bars.</source>
        <translation>上层钢筋的直径。</translation>
    </message>
    <message>
        <source>Lower bar diameter</source>
        <translation>下层钢筋直径</translation>
    </message>
    <message>
        <source>Diameter of the lower bars.</source>
        <translation>下层钢筋的直径。</translation>
    </message>
    <message>
        <source>Upper bar spacing</source>
        <translation>上层钢筋间距</translation>
    </message>
    <message>
        <source>Distance between neighbouring upper bars.</source>
        <translation>相邻上层钢筋之间的距离。</translation>
    </message>
    <message>
        <source>Lower bar spacing</source>
        <translation>下层钢筋间距</translation>
    </message>
    <message>
        <source>Distance between neighbouring lower bars.</source>
        <translation>相邻下层钢筋之间的距离。</translation>
    </message>
    <message>
        <source>Overhang</source>
        <translation>伸出长度</translation>
    </message>
    <message>
        <source>How far each bar reaches beyond its outermost crossing.</source>
        <translation>每根钢筋伸出其最外侧交叉点的长度。</translation>
    </message>
    <message>
        <source>Crossing angle</source>
        <translation>交叉角</translation>
    </message>
    <message>
        <source>Angle between the upper and the lower bars, seen from above.</source>
        <translation>俯视时上层与下层钢筋之间的夹角。</translation>
    </message>
    <message>
        <source>Gaps</source>
        <translation>间隙</translation>
    </message>
    <message>
        <source>Gap at each crossing, comma-separated, upper bar by upper bar (for each upper bar its gaps over the lower bars in order); they must change linearly along an upper bar. Empty = chosen from the seed, some under 2 mm and some over.</source>
        <translation>每个交叉点的间隙，逗号分隔，按上层钢筋逐根给出（每根上层钢筋依次给出其在各下层钢筋上方的间隙）；沿一根上层钢筋须线性变化。留空则由种子选取，部分小于 2 mm，部分大于 2 mm。</translation>
    </message>
    <message>
        <source>Support block size</source>
        <translation>支撑块尺寸</translation>
    </message>
    <message>
        <source>Side of the square support blocks under both ends of every lower bar (their height is table_gap_mm).</source>
        <translation>每根下层钢筋两端下方方形支撑块的边长（其高度为 table_gap_mm）。</translation>
    </message>
    <message>
        <source>Main pipe radius</source>
        <translation>主管半径</translation>
    </message>
    <message>
        <source>Outer radius R of the main (horizontal) pipe.</source>
        <translation>主管（水平）的外半径 R。</translation>
    </message>
    <message>
        <source>Branch pipe radius</source>
        <translation>支管半径</translation>
    </message>
    <message>
        <source>Outer radius r &lt;= R of the branch (vertical) pipe.</source>
        <translation>支管（竖直）的外半径 r &lt;= R。</translation>
    </message>
    <message>
        <source>Main pipe length</source>
        <translation>主管长度</translation>
    </message>
    <message>
        <source>Length of the main pipe (closed ends).</source>
        <translation>主管的长度（两端封闭）。</translation>
    </message>
    <message>
        <source>Branch pipe length</source>
        <translation>支管长度</translation>
    </message>
    <message>
        <source>Height of the branch pipe&apos;s closed end above the main pipe&apos;s axis.</source>
        <translation>支管封闭端高出主管轴线的高度。</translation>
    </message>
    <message>
        <source>Weld length</source>
        <translation>焊缝长度</translation>
    </message>
    <message>
        <source>Length of the plates and of the weld along the joint.</source>
        <translation>板和焊缝沿接头方向的长度。</translation>
    </message>
    <message>
        <source>Base plate width</source>
        <translation>底板宽度</translation>
    </message>
    <message>
        <source>Width of the base plate across the joint (the rib stands in its middle).</source>
        <translation>底板横跨接头的宽度（肋板立于其中间）。</translation>
    </message>
    <message>
        <source>Base plate thickness</source>
        <translation>底板厚度</translation>
    </message>
    <message>
        <source>Thickness of the base plate.</source>
        <translation>底板的厚度。</translation>
    </message>
    <message>
        <source>Rib plate height</source>
        <translation>肋板高度</translation>
    </message>
    <message>
        <source>Height of the rib plate above the base, along the rib.</source>
        <translation>肋板高出底板的高度，沿肋板方向。</translation>
    </message>
    <message>
        <source>Rib plate thickness</source>
        <translation>肋板厚度</translation>
    </message>
    <message>
        <source>Thickness of the rib plate.</source>
        <translation>肋板的厚度。</translation>
    </message>
    <message>
        <source>Welding angle</source>
        <translation>焊接角度</translation>
    </message>
    <message>
        <source>Angle between the rib and the base on the weld side (90 = square joint).</source>
        <translation>焊缝一侧肋板与底板之间的夹角（90 为直角接头）。</translation>
    </message>
    <message>
        <source>Leg height</source>
        <translation>焊脚高度</translation>
    </message>
    <message>
        <source>Leg height h at the start of the weld: root line to the toe on the rib, along the rib.</source>
        <translation>焊缝起点处的焊脚高度 h：沿肋板从根部线到肋板上的焊趾。</translation>
    </message>
    <message>
        <source>Leg width</source>
        <translation>焊脚宽度</translation>
    </message>
    <message>
        <source>Leg width b at the start of the weld: root line to the toe on the base, along the base.</source>
        <translation>焊缝起点处的焊脚宽度 b：沿底板从根部线到底板上的焊趾。</translation>
    </message>
    <message>
        <source>Leg height at the end</source>
        <translation>末端焊脚高度</translation>
    </message>
    <message>
        <source>Leg height at the end of the weld, varying linearly from the start; 0 = same as at the start.</source>
        <translation>焊缝末端的焊脚高度，从起点线性变化；0 表示与起点相同。</translation>
    </message>
    <message>
        <source>Leg width at the end</source>
        <translation>末端焊脚宽度</translation>
    </message>
    <message>
        <source>Leg width at the end of the weld, varying linearly from the start; 0 = same as at the start.</source>
        <translation>焊缝末端的焊脚宽度，从起点线性变化；0 表示与起点相同。</translation>
    </message>
    <message>
        <source>Convexity</source>
        <translation>凸度</translation>
    </message>
    <message>
        <source>How far the bead&apos;s circular arc through the two toes bulges out beyond their straight line at its middle; negative = concave.</source>
        <translation>焊道经过两个焊趾的圆弧在中部凸出两焊趾连线的距离；负值表示内凹。</translation>
    </message>
    <message>
        <source>Clamps</source>
        <translation>压板</translation>
    </message>
    <message>
        <source>Clamp pads (20 mm along the weld, 25 mm across, 15 mm high) pressing the base plate&apos;s edge on the weld side, spread evenly along the weld.</source>
        <translation>压板（沿焊缝 20 mm、横向 25 mm、高 15 mm）压住焊接侧底板边缘，沿焊缝均匀分布。</translation>
    </message>
    <message>
        <source>Spatter</source>
        <translation>飞溅</translation>
    </message>
    <message>
        <source>Weld spatter: this many half-buried balls (0.2-0.8 mm radius) on the base plate and the rib beside the bead, at least 2 mm beyond its toes.</source>
        <translation>焊接飞溅：在焊道旁的底板和筋板上放置这么多半埋的小球（半径 0.2-0.8 mm），距焊趾至少 2 mm。</translation>
    </message>
    <message>
        <source>Beads on both sides</source>
        <translation>双面焊道</translation>
    </message>
    <message>
        <source>Weld the far side of the rib too (with the same legs).</source>
        <translation>肋板另一侧也焊接（焊脚相同）。</translation>
    </message>
    <message>
        <source>Opening angle</source>
        <translation>坡口角度</translation>
    </message>
    <message>
        <source>Included angle between the two bevels.</source>
        <translation>两个坡口面之间的夹角。</translation>
    </message>
    <message>
        <source>Groove depth</source>
        <translation>坡口深度</translation>
    </message>
    <message>
        <source>Depth of the bevels, from the plate top to the root faces.</source>
        <translation>坡口深度，从板的上表面到钝边。</translation>
    </message>
    <message>
        <source>Root face</source>
        <translation>钝边</translation>
    </message>
    <message>
        <source>Height of the vertical root faces below the bevels (plate thickness = depth + root face).</source>
        <translation>坡口下方竖直钝边的高度（板厚 = 深度 + 钝边）。</translation>
    </message>
    <message>
        <source>Root gap</source>
        <translation>根部间隙</translation>
    </message>
    <message>
        <source>Gap between the two root faces.</source>
        <translation>两个钝边之间的间隙。</translation>
    </message>
    <message>
        <source>Plate width</source>
        <translation>板宽</translation>
    </message>
    <message>
        <source>Width of each plate, from its root face outwards.</source>
        <translation>每块板从其钝边向外的宽度。</translation>
    </message>
    <message>
        <source>Length of the plates along the groove.</source>
        <translation>板沿坡口方向的长度。</translation>
    </message>
    <message>
        <source>T-joint inspection</source>
        <translation>T 形接头检测</translation>
    </message>
    <message>
        <source>Finds the base and the rib plate in a raw scan, the root line where they meet, and measures the fillet weld in slices along its whole length.</source>
        <translation>在原始扫描中找到底板和肋板以及两者相交的根部线，并沿角焊缝全长逐切片进行测量。</translation>
    </message>
    <message>
        <source>default: plates found in any camera frame, every slice along the weld; paper: seed 002 as published (hand-set pass-through ranges, FPFH weld line), for comparison.</source>
        <translation>default：可在任意相机坐标系中找到板，沿焊缝逐个切片；paper：按发表的 seed 002（手工设定的直通滤波范围、FPFH 焊缝线），用于对比。</translation>
    </message>
    <message>
        <source>Slice step</source>
        <translation>切片间距</translation>
    </message>
    <message>
        <source>Distance between neighbouring slices along the weld.</source>
        <translation>沿焊缝相邻切片之间的距离。</translation>
    </message>
    <message>
        <source>Slice width</source>
        <translation>切片宽度</translation>
    </message>
    <message>
        <source>Thickness of the band of points measured in each slice; 0 = the slice step.</source>
        <translation>每个切片中测量的点带厚度；0 表示等于切片间距。</translation>
    </message>
    <message>
        <source>Toe threshold</source>
        <translation>焊趾阈值</translation>
    </message>
    <message>
        <source>The profile leaves a plate where it rises more than this many noise sigmas (of the plate fit) above it.</source>
        <translation>当轮廓高出板面超过此倍数的噪声 sigma（板拟合的）时，认为轮廓离开该板。</translation>
    </message>
    <message>
        <source>Toe sustain length</source>
        <translation>焊趾持续长度</translation>
    </message>
    <message>
        <source>A departure from the plate counts as the toe only when it lasts this long towards the root (single outliers do not).</source>
        <translation>只有当偏离板面朝根部方向持续此长度时才算作焊趾（单个离群点不算）。</translation>
    </message>
    <message>
        <source>Plane distance</source>
        <translation>平面距离</translation>
    </message>
    <message>
        <source>RANSAC inlier distance when finding the plates; 0 = six times the noise measured on the largest plane.</source>
        <translation>寻找板时的 RANSAC 内点距离；0 表示最大平面上测得噪声的六倍。</translation>
    </message>
    <message>
        <source>Base plate</source>
        <translation>底板</translation>
    </message>
    <message>
        <source>Which plate is the base: auto (the plate with a surface behind it, such as the table, or reaching beyond the rib), or the plate whose normal is nearest this scan axis.</source>
        <translation>哪块板为底板：auto（其后有表面的板，例如工作台，或延伸超出肋板的板），或法向量最接近此扫描轴的板。</translation>
    </message>
    <message>
        <source>Planes sought</source>
        <translation>搜索的平面数</translation>
    </message>
    <message>
        <source>How many dominant planes (plates, table, plate edges) are extracted before the joint is chosen among them.</source>
        <translation>在从中选出接头之前，要提取多少个主平面（板、工作台、板边）。</translation>
    </message>
    <message>
        <source>Detection sample</source>
        <translation>检测采样</translation>
    </message>
    <message>
        <source>Points of the scan used to find the plates; the measurement itself uses every point.</source>
        <translation>用于寻找板的扫描点数；测量本身使用全部点。</translation>
    </message>
    <message>
        <source>Seed of the RANSAC sampling; the same seed gives the same result.</source>
        <translation>RANSAC 采样的种子；相同的种子得到相同的结果。</translation>
    </message>
    <message>
        <source>T-joint inspection, seed 002</source>
        <translation type="vanished">T 形接头检测，seed 002</translation>
    </message>
    <message>
        <source>Seed 002&apos;s pipeline with its published values: pass-through, 1 mm voxel grid, region growing, FPFH weld line, RANSAC planes, thin slices with farthest-point endpoints.</source>
        <translation>seed 002 的流程及其发表的参数值：直通滤波、1 mm 体素网格、区域生长、FPFH 焊缝线、RANSAC 平面、以最远点为端点的薄切片。</translation>
    </message>
    <message>
        <source>Pass-through x min</source>
        <translation>直通滤波 x 最小值</translation>
    </message>
    <message>
        <source>Lower x limit of the paper&apos;s pass-through (Sect. 3.1).</source>
        <translation>论文中直通滤波的 x 下限（第 3.1 节）。</translation>
    </message>
    <message>
        <source>Pass-through x max</source>
        <translation>直通滤波 x 最大值</translation>
    </message>
    <message>
        <source>Upper x limit of the pass-through.</source>
        <translation>直通滤波的 x 上限。</translation>
    </message>
    <message>
        <source>Pass-through y min</source>
        <translation>直通滤波 y 最小值</translation>
    </message>
    <message>
        <source>Lower y limit of the pass-through.</source>
        <translation>直通滤波的 y 下限。</translation>
    </message>
    <message>
        <source>Pass-through y max</source>
        <translation>直通滤波 y 最大值</translation>
    </message>
    <message>
        <source>Upper y limit of the pass-through.</source>
        <translation>直通滤波的 y 上限。</translation>
    </message>
    <message>
        <source>Pass-through z min</source>
        <translation>直通滤波 z 最小值</translation>
    </message>
    <message>
        <source>Lower z limit of the pass-through.</source>
        <translation>直通滤波的 z 下限。</translation>
    </message>
    <message>
        <source>Pass-through z max</source>
        <translation>直通滤波 z 最大值</translation>
    </message>
    <message>
        <source>Upper z limit of the pass-through.</source>
        <translation>直通滤波的 z 上限。</translation>
    </message>
    <message>
        <source>Voxel grid edge before region growing.</source>
        <translation>区域生长之前的体素边长。</translation>
    </message>
    <message>
        <source>Region growing neighbours</source>
        <translation>区域生长邻点数</translation>
    </message>
    <message>
        <source>N_neighbor of the region growing.</source>
        <translation>区域生长的 N_neighbor。</translation>
    </message>
    <message>
        <source>Region growing smoothness</source>
        <translation>区域生长平滑度</translation>
    </message>
    <message>
        <source>H_smooth of the region growing.</source>
        <translation>区域生长的 H_smooth。</translation>
    </message>
    <message>
        <source>Region growing curvature</source>
        <translation>区域生长曲率</translation>
    </message>
    <message>
        <source>Z_curvature of the region growing.</source>
        <translation>区域生长的 Z_curvature。</translation>
    </message>
    <message>
        <source>Region growing minimum size</source>
        <translation>区域生长最少点数</translation>
    </message>
    <message>
        <source>S_number: smallest region kept.</source>
        <translation>S_number：保留的最小区域。</translation>
    </message>
    <message>
        <source>FPFH normal neighbours</source>
        <translation>FPFH 法向量邻点数</translation>
    </message>
    <message>
        <source>N1: neighbours of the normals the FPFH uses.</source>
        <translation>N1：FPFH 所用法向量的邻点数。</translation>
    </message>
    <message>
        <source>FPFH radius factor</source>
        <translation>FPFH 半径系数</translation>
    </message>
    <message>
        <source>FPFH search radius r = factor x d1 (Eq. 3).</source>
        <translation>FPFH 搜索半径 r = 系数 x d1（式 3）。</translation>
    </message>
    <message>
        <source>FPFH bin</source>
        <translation>FPFH 直方图区间</translation>
    </message>
    <message>
        <source>The FPFH bin that separates weld-line points.</source>
        <translation>用于分离焊缝线点的 FPFH 直方图区间。</translation>
    </message>
    <message>
        <source>FPFH threshold</source>
        <translation>FPFH 阈值</translation>
    </message>
    <message>
        <source>beta: a point whose bin value is below it is on the weld line.</source>
        <translation>beta：区间值低于此值的点位于焊缝线上。</translation>
    </message>
    <message>
        <source>RANSAC distance</source>
        <translation>RANSAC 距离</translation>
    </message>
    <message>
        <source>T_dis of the plates&apos; RANSAC planes.</source>
        <translation>板的 RANSAC 平面的 T_dis。</translation>
    </message>
    <message>
        <source>RANSAC iterations</source>
        <translation>RANSAC 迭代次数</translation>
    </message>
    <message>
        <source>m_iter of the plates&apos; RANSAC planes.</source>
        <translation>板的 RANSAC 平面的 m_iter。</translation>
    </message>
    <message>
        <source>Slice thickness factor</source>
        <translation>切片厚度系数</translation>
    </message>
    <message>
        <source>Slice thickness delta = factor x d1 (Eq. 5).</source>
        <translation>切片厚度 delta = 系数 x d1（式 5）。</translation>
    </message>
    <message>
        <source>Slice positions</source>
        <translation>切片位置</translation>
    </message>
    <message>
        <source>Distance between the positions along the weld where the paper&apos;s thin slices are taken (it measures at several locations and averages).</source>
        <translation>沿焊缝取论文薄切片的各位置之间的距离（在多个位置测量后取平均）。</translation>
    </message>
    <message>
        <source>Weld grading</source>
        <translation>焊缝评级</translation>
    </message>
    <message>
        <source>Grades the measured weld against ISO 5817 and AWS D1.1 limit tables.</source>
        <translation>按 ISO 5817 和 AWS D1.1 的限值表对测得的焊缝进行评级。</translation>
    </message>
    <message>
        <source>Quality level</source>
        <translation>质量等级</translation>
    </message>
    <message>
        <source>The ISO 5817 quality level on the drawing; the verdict is given at it.</source>
        <translation>图纸上的 ISO 5817 质量等级；按此等级给出判定。</translation>
    </message>
    <message>
        <source>Nominal throat</source>
        <translation>名义焊喉厚度</translation>
    </message>
    <message>
        <source>Throat thickness a on the drawing, for ISO 5817&apos;s throat checks; 0 = not given (those checks are skipped).</source>
        <translation>图纸上的焊喉厚度 a，用于 ISO 5817 的焊喉检查；0 表示未给定（跳过这些检查）。</translation>
    </message>
    <message>
        <source>Nominal leg</source>
        <translation>名义焊脚</translation>
    </message>
    <message>
        <source>Fillet weld size (leg) on the drawing, for AWS D1.1&apos;s undersize check; 0 = not given.</source>
        <translation>图纸上的角焊缝尺寸（焊脚），用于 AWS D1.1 的尺寸不足检查；0 表示未给定。</translation>
    </message>
    <message>
        <source>Fillet seam path</source>
        <translation>角焊缝路径</translation>
    </message>
    <message>
        <source>A torch path along the root line of a T-joint.</source>
        <translation>沿 T 形接头根部线的焊枪路径。</translation>
    </message>
    <message>
        <source>Stand-off</source>
        <translation>偏置距离</translation>
    </message>
    <message>
        <source>Distance of the tool centre point from the root, up the torch axis.</source>
        <translation>工具中心点 (TCP) 沿焊枪轴线向上距根部的距离。</translation>
    </message>
    <message>
        <source>Work angle</source>
        <translation>工作角</translation>
    </message>
    <message>
        <source>Angle of the torch from the base plate towards the rib; 0 = on the bisector of the joint.</source>
        <translation>焊枪从底板向肋板倾斜的角度；0 表示位于接头角平分线上。</translation>
    </message>
    <message>
        <source>Travel angle</source>
        <translation>行进角</translation>
    </message>
    <message>
        <source>Tilt of the torch along the travel: positive pushes (the wire points ahead), negative drags.</source>
        <translation>焊枪沿行进方向的倾角：正值为推焊（焊丝指向前方），负值为拉焊。</translation>
    </message>
    <message>
        <source>Reverse travel</source>
        <translation>反向焊接</translation>
    </message>
    <message>
        <source>Weld from the end of the root line back to its start.</source>
        <translation>从根部线末端焊回起点。</translation>
    </message>
    <message>
        <source>Pose spacing</source>
        <translation>位姿间距</translation>
    </message>
    <message>
        <source>Distance between the poses along the weld; 0 = start and end only.</source>
        <translation>沿焊缝相邻位姿之间的距离；0 表示仅起点和终点。</translation>
    </message>
    <message>
        <source>The approach point lies this far up the torch axis from the start.</source>
        <translation>接近点位于起点沿焊枪轴线向上此距离处。</translation>
    </message>
    <message>
        <source>Retreat distance</source>
        <translation>退出距离</translation>
    </message>
    <message>
        <source>The retreat point lies this far up the torch axis from the end.</source>
        <translation>退出点位于终点沿焊枪轴线向上此距离处。</translation>
    </message>
    <message>
        <source>Welding speed</source>
        <translation>焊接速度</translation>
    </message>
    <message>
        <source>Travel speed while welding.</source>
        <translation>焊接时的行进速度。</translation>
    </message>
    <message>
        <source>Steel mesh planner</source>
        <translation>钢筋网规划器</translation>
    </message>
    <message>
        <source>Finds the bars of a steel mesh, every crossing, its gap and process, and the welding points P, E1, F1, G1, H1 (seed 000).</source>
        <translation>找出钢筋网的各根钢筋、每个交叉点及其间隙和工艺，以及焊接点 P、E1、F1、G1、H1（seed 000）。</translation>
    </message>
    <message>
        <source>default: bars fitted as cylinders, gap = axis distance - both radii; paper: seed 000&apos;s chain (RANSAC lines, SVD lines, gap = D_MN - d_up), for comparison.</source>
        <translation>default：钢筋拟合为圆柱，间隙 = 轴线距离 - 两个半径；paper：seed 000 的流程（RANSAC 直线、SVD 直线、间隙 = D_MN - d_up），用于对比。</translation>
    </message>
    <message>
        <source>Measured diameter of the upper bars; 0 = fit it from the scan (the paper&apos;s method needs it).</source>
        <translation>上层钢筋的实测直径；0 表示从扫描中拟合（论文方法需要此值）。</translation>
    </message>
    <message>
        <source>Measured diameter of the lower bars; 0 = fit it from the scan (the paper&apos;s method needs it).</source>
        <translation>下层钢筋的实测直径；0 表示从扫描中拟合（论文方法需要此值）。</translation>
    </message>
    <message>
        <source>Spot welding gap limit</source>
        <translation>点焊间隙上限</translation>
    </message>
    <message>
        <source>Crossings with a gap under this are spot welded, the others arc welded (seed 000: 2 mm).</source>
        <translation>间隙小于此值的交叉点采用点焊，其余采用弧焊（seed 000：2 mm）。</translation>
    </message>
    <message>
        <source>Large gap</source>
        <translation>大间隙</translation>
    </message>
    <message>
        <source>Arc welds with a gap over this get large_gap_passes passes.</source>
        <translation>间隙大于此值的弧焊焊缝采用 large_gap_passes 道焊接。</translation>
    </message>
    <message>
        <source>Arc passes</source>
        <translation>弧焊道数</translation>
    </message>
    <message>
        <source>Passes of an arc weld (H1 -&gt; E1 -&gt; G1, then back) when the gap is not large.</source>
        <translation>间隙不大时弧焊焊缝的焊道数（H1 -&gt; E1 -&gt; G1，然后返回）。</translation>
    </message>
    <message>
        <source>Large-gap passes</source>
        <translation>大间隙焊道数</translation>
    </message>
    <message>
        <source>Passes of an arc weld whose gap is over large_gap_mm.</source>
        <translation>间隙大于 large_gap_mm 的弧焊焊缝的焊道数。</translation>
    </message>
    <message>
        <source>Torch tilt</source>
        <translation>焊枪倾角</translation>
    </message>
    <message>
        <source>Tilt of the torch from straight down, away from the upper bar (towards E1&apos;s side).</source>
        <translation>焊枪偏离竖直向下方向、背离上层钢筋（朝 E1 一侧）的倾角。</translation>
    </message>
    <message>
        <source>Arc welding speed</source>
        <translation>弧焊速度</translation>
    </message>
    <message>
        <source>Travel speed of the arc welds in the plan.</source>
        <translation>规划中弧焊焊缝的行进速度。</translation>
    </message>
    <message>
        <source>Background distance</source>
        <translation>背景距离</translation>
    </message>
    <message>
        <source>Points this close to the dominant background plane (the table) are removed.</source>
        <translation>与主背景平面（工作台）距离在此范围内的点将被去除。</translation>
    </message>
    <message>
        <source>Maximum height</source>
        <translation>最大高度</translation>
    </message>
    <message>
        <source>Points farther than this above the background plane are ignored.</source>
        <translation>高出背景平面超过此值的点将被忽略。</translation>
    </message>
    <message>
        <source>Cylinder fit tolerance</source>
        <translation>圆柱拟合容差</translation>
    </message>
    <message>
        <source>Points within this distance of a bar&apos;s cylinder belong to the bar (a few times the scan noise).</source>
        <translation>与钢筋圆柱面距离在此范围内的点属于该钢筋（扫描噪声的几倍）。</translation>
    </message>
    <message>
        <source>Minimum points per bar</source>
        <translation>每根钢筋最少点数</translation>
    </message>
    <message>
        <source>A bar needs at least this many points.</source>
        <translation>一根钢筋至少需要这么多点。</translation>
    </message>
    <message>
        <source>Minimum bar length</source>
        <translation>最小钢筋长度</translation>
    </message>
    <message>
        <source>A bar&apos;s points must span at least this length (and three diameters).</source>
        <translation>一根钢筋的点至少须跨越此长度（以及三倍直径）。</translation>
    </message>
    <message>
        <source>Minimum crossing angle</source>
        <translation>最小交叉角</translation>
    </message>
    <message>
        <source>Bars closer than this to parallel belong to the same layer direction.</source>
        <translation>夹角小于此值（接近平行）的钢筋属于同一层方向。</translation>
    </message>
    <message>
        <source>Seed of the random samples (the same seed gives the same result).</source>
        <translation>随机采样的种子（相同的种子得到相同的结果）。</translation>
    </message>
    <message>
        <source>Paper: pass-through field</source>
        <translation type="vanished">论文：直通滤波字段</translation>
    </message>
    <message>
        <source>paper method: the field its pass-through cuts (seed 000: x).</source>
        <translation>论文方法：其直通滤波截取的字段（seed 000：x）。</translation>
    </message>
    <message>
        <source>Paper: pass-through minimum</source>
        <translation type="vanished">论文：直通滤波最小值</translation>
    </message>
    <message>
        <source>paper method: pass-through lower limit (seed 000: -10).</source>
        <translation>论文方法：直通滤波下限（seed 000：-10）。</translation>
    </message>
    <message>
        <source>Paper: pass-through maximum</source>
        <translation type="vanished">论文：直通滤波最大值</translation>
    </message>
    <message>
        <source>paper method: pass-through upper limit (seed 000: 140).</source>
        <translation>论文方法：直通滤波上限（seed 000：140）。</translation>
    </message>
    <message>
        <source>Paper: plane threshold</source>
        <translation type="vanished">论文：平面阈值</translation>
    </message>
    <message>
        <source>paper method: RANSAC plane threshold, the outliers are kept (seed 000: 6).</source>
        <translation>论文方法：RANSAC 平面阈值，保留外点（seed 000：6）。</translation>
    </message>
    <message>
        <source>Paper: plane iterations</source>
        <translation type="vanished">论文：平面迭代次数</translation>
    </message>
    <message>
        <source>paper method: RANSAC plane iterations.</source>
        <translation>论文方法：RANSAC 平面迭代次数。</translation>
    </message>
    <message>
        <source>Paper: line threshold</source>
        <translation type="vanished">论文：直线阈值</translation>
    </message>
    <message>
        <source>paper method: RANSAC line clustering threshold (seed 000: 10).</source>
        <translation>论文方法：RANSAC 直线聚类阈值（seed 000：10）。</translation>
    </message>
    <message>
        <source>Paper: line iterations</source>
        <translation type="vanished">论文：直线迭代次数</translation>
    </message>
    <message>
        <source>paper method: RANSAC line iterations per bar.</source>
        <translation>论文方法：每根钢筋的 RANSAC 直线迭代次数。</translation>
    </message>
    <message>
        <source>Paper: outlier radius</source>
        <translation type="vanished">论文：离群点半径</translation>
    </message>
    <message>
        <source>paper method: radius outlier removal radius per bar (seed 000: 2.5).</source>
        <translation>论文方法：每根钢筋的半径离群点去除半径（seed 000：2.5）。</translation>
    </message>
    <message>
        <source>Paper: outlier neighbours</source>
        <translation type="vanished">论文：离群点邻点数</translation>
    </message>
    <message>
        <source>paper method: radius outlier removal minimum neighbours (seed 000: 12).</source>
        <translation>论文方法：半径离群点去除的最少邻点数（seed 000：12）。</translation>
    </message>
    <message>
        <source>B-spline fit</source>
        <translation>B 样条拟合</translation>
    </message>
    <message>
        <source>Least-squares B-spline through noisy seam points (seed 001, seed 004).</source>
        <translation>通过含噪焊缝点的最小二乘 B 样条（seed 001、seed 004）。</translation>
    </message>
    <message>
        <source>Control points</source>
        <translation>控制点</translation>
    </message>
    <message>
        <source>Number of control points (seed 001: 10).</source>
        <translation>控制点数量（seed 001：10）。</translation>
    </message>
    <message>
        <source>Degree</source>
        <translation>次数</translation>
    </message>
    <message>
        <source>Polynomial degree of the spans (3 = cubic).</source>
        <translation>各段的多项式次数（3 = 三次）。</translation>
    </message>
    <message>
        <source>Closed</source>
        <translation>闭合</translation>
    </message>
    <message>
        <source>A closed loop (a pipe saddle) instead of an open seam.</source>
        <translation>闭合环线（管子马鞍形焊缝），而不是开放焊缝。</translation>
    </message>
    <message>
        <source>Parameter corrections</source>
        <translation>参数修正</translation>
    </message>
    <message>
        <source>Times the points&apos; curve parameters are moved to their nearest curve points and the control points solved again.</source>
        <translation>将各点的曲线参数移到其最近曲线点并重新求解控制点的次数。</translation>
    </message>
    <message>
        <source>Cone-block user frame</source>
        <translation>锥块用户坐标系</translation>
    </message>
    <message>
        <source>Finds the cone calibration blocks, fits each cone&apos;s apex and builds the three-point user frame; with taught points, the camera&apos;s pose in the robot base.</source>
        <translation>找出锥形标定块，拟合每个锥的锥顶并建立三点用户坐标系；若有示教点，还求出相机在机器人基坐标系中的位姿。</translation>
    </message>
    <message>
        <source>Number of blocks expected in the scan; 0 = as many as are found (at least 3).</source>
        <translation>扫描中预期的块数；0 表示找到多少算多少（至少 3 个）。</translation>
    </message>
    <message>
        <source>Block diameter</source>
        <translation>块直径</translation>
    </message>
    <message>
        <source>Diameter of the blocks; 0 = measured from the round clusters.</source>
        <translation>块的直径；0 表示从圆形聚类中测量。</translation>
    </message>
    <message>
        <source>Table band</source>
        <translation>工作台带宽</translation>
    </message>
    <message>
        <source>Points this close to the table plane are removed with it.</source>
        <translation>与工作台平面距离在此范围内的点随平面一起去除。</translation>
    </message>
    <message>
        <source>Cluster gap</source>
        <translation>聚类间隙</translation>
    </message>
    <message>
        <source>Minimum points</source>
        <translation>最少点数</translation>
    </message>
    <message>
        <source>Clusters with fewer points are not blocks.</source>
        <translation>点数更少的聚类不是块。</translation>
    </message>
    <message>
        <source>Fixed half-angle</source>
        <translation>固定半角</translation>
    </message>
    <message>
        <source>The cones&apos; machined half-angle, held fixed in the fit; 0 = fitted.</source>
        <translation>锥的加工半角，在拟合中保持固定；0 表示参与拟合。</translation>
    </message>
    <message>
        <source>Sensor noise</source>
        <translation>传感器噪声</translation>
    </message>
    <message>
        <source>The scanner&apos;s noise (1 sigma) that scales the robust loss; 0 = estimated from each cone&apos;s residuals.</source>
        <translation>扫描仪噪声（1 sigma），用于缩放稳健损失；0 表示由每个锥的残差估计。</translation>
    </message>
    <message>
        <source>Robust loss scale</source>
        <translation>稳健损失尺度</translation>
    </message>
    <message>
        <source>Residuals beyond this many noise sigmas count linearly (Huber loss).</source>
        <translation>超过此倍数噪声 sigma 的残差按线性计（Huber 损失）。</translation>
    </message>
    <message>
        <source>Tip trim</source>
        <translation>锥尖裁剪</translation>
    </message>
    <message>
        <source>Points closer than this to the apex (along the surface) are not fitted.</source>
        <translation>（沿表面）距锥顶小于此值的点不参与拟合。</translation>
    </message>
    <message>
        <source>Rim trim</source>
        <translation>边缘裁剪</translation>
    </message>
    <message>
        <source>Points closer than this to the cone&apos;s rim (along the surface) are not fitted.</source>
        <translation>（沿表面）距锥边缘小于此值的点不参与拟合。</translation>
    </message>
    <message>
        <source>RANSAC band</source>
        <translation>RANSAC 带宽</translation>
    </message>
    <message>
        <source>Inlier band of the RANSAC start.</source>
        <translation>RANSAC 初始化的内点带宽。</translation>
    </message>
    <message>
        <source>Upper limit on the cone hypotheses per block (fewer when the cone is clear).</source>
        <translation>每块的锥假设数上限（锥明确时会更少）。</translation>
    </message>
    <message>
        <source>Z rule</source>
        <translation>Z 规则</translation>
    </message>
    <message>
        <source>vendor: Z = (PB-PA) x (PC-PA) as KUKA, Fanuc and Yaskawa teach a user frame; paper: Z = (PC-PA) x (PB-PA) as seed 003 writes it (Z and Y flipped).</source>
        <translation>vendor：Z = (PB-PA) x (PC-PA)，与 KUKA、Fanuc 和 Yaskawa 示教用户坐标系的方式相同；paper：Z = (PC-PA) x (PB-PA)，按 seed 003 的写法（Z 和 Y 反向）。</translation>
    </message>
    <message>
        <source>Camera fit</source>
        <translation>相机拟合</translation>
    </message>
    <message>
        <source>least_squares: rigid fit over the taught points; three_point: the paper&apos;s composition of the two three-point frames (PA, PB, PC only).</source>
        <translation>least_squares：对示教点做刚体拟合；three_point：论文中两个三点坐标系的组合（仅 PA、PB、PC）。</translation>
    </message>
    <message>
        <source>Fitted taught points</source>
        <translation>参与拟合的示教点</translation>
    </message>
    <message>
        <source>Taught points used in the camera fit: 0 = all; n = the first n (at least 3), the others are checkpoints.</source>
        <translation>相机拟合所用的示教点：0 表示全部；n 表示前 n 个（至少 3 个），其余为检查点。</translation>
    </message>
    <message>
        <source>Match tolerance</source>
        <translation>匹配容差</translation>
    </message>
    <message>
        <source>Largest RMS side-length difference of the taught and the fitted triangle, and largest distance of a further taught point from its apex.</source>
        <translation>示教三角形与拟合三角形边长差的最大 RMS，以及其余示教点到其锥顶的最大距离。</translation>
    </message>
    <message>
        <source>Scan to paper frame</source>
        <translation type="vanished">扫描到论文坐标系</translation>
    </message>
    <message>
        <source>Rigid transform (4x4, row-major) from the scan into the paper&apos;s frame (weld along x, base towards +y, z up) applied before the pass-through; results are given back in the scan frame.</source>
        <translation>在直通滤波之前施加的、从扫描到论文坐标系（焊缝沿 x，底板朝 +y，z 向上）的刚体变换（4x4，行优先）；结果以扫描坐标系给出。</translation>
    </message>
    <message>
        <source>Imperfection tolerance</source>
        <translation>缺欠容差</translation>
    </message>
    <message>
        <source>Deviations up to this size (the measurement&apos;s uncertainty) are not imperfections: a throat this much under the nominal is not too small and adds no short-imperfection length.</source>
        <translation>不超过此值（测量不确定度）的偏差不算缺欠：比名义值小这么多的焊喉厚度不算过小，也不计入短缺欠长度。</translation>
    </message>
    <message>
        <source>Largest bar diameter</source>
        <translation>最大钢筋直径</translation>
    </message>
    <message>
        <source>No bar is thicker than this (it separates bars from broader things).</source>
        <translation>钢筋不会比此值更粗（用于区分钢筋与更宽的物体）。</translation>
    </message>
    <message>
        <source>RANSAC line</source>
        <translation>RANSAC 直线</translation>
    </message>
    <message>
        <source>Finds straight lines (a bar seen as a line, an edge) and keeps their points or the other points.</source>
        <translation>寻找直线（视为直线的钢筋、边缘），保留其点或其余的点。</translation>
    </message>
    <message>
        <source>RANSAC circle</source>
        <translation>RANSAC 圆</translation>
    </message>
    <message>
        <source>Finds circles in 3D (a hole&apos;s rim, a pipe&apos;s cut edge) and keeps their points or the other points.</source>
        <translation>寻找三维圆（孔的边缘、管子的切割边），保留其点或其余的点。</translation>
    </message>
    <message>
        <source>RANSAC sphere</source>
        <translation>RANSAC 球</translation>
    </message>
    <message>
        <source>Finds spheres (calibration balls) and keeps their points or the other points.</source>
        <translation>寻找球（标定球），保留其点或其余的点。</translation>
    </message>
    <message>
        <source>RANSAC cylinder</source>
        <translation>RANSAC 圆柱</translation>
    </message>
    <message>
        <source>Finds cylinders (round bars, pipes) from points and their normals and keeps their points or the other points.</source>
        <translation>根据点及其法向量寻找圆柱（圆钢、管子），保留其点或其余的点。</translation>
    </message>
    <message>
        <source>Points this close to the model are its inliers.</source>
        <translation>与模型距离在此范围内的点为其内点。</translation>
    </message>
    <message>
        <source>Upper limit on the hypotheses drawn per model (fewer when the model is clear).</source>
        <translation>每个模型抽取的假设数上限（模型明确时会更少）。</translation>
    </message>
    <message>
        <source>inliers: keep the models&apos; points; outliers: remove the models.</source>
        <translation>inliers：保留模型上的点；outliers：去除模型。</translation>
    </message>
    <message>
        <source>Models</source>
        <translation>模型数</translation>
    </message>
    <message>
        <source>How many models to extract one after another, each from the points the earlier ones left; each gets its own id.</source>
        <translation>依次提取多少个模型，每个都从前面模型剩下的点中提取；每个模型有自己的编号。</translation>
    </message>
    <message>
        <source>Minimum inliers</source>
        <translation>最少内点数</translation>
    </message>
    <message>
        <source>A second or later model with fewer inliers ends the search.</source>
        <translation>第二个及以后的模型内点少于此数时，搜索结束。</translation>
    </message>
    <message>
        <source>Minimum radius</source>
        <translation>最小半径</translation>
    </message>
    <message>
        <source>Models with a smaller radius are rejected.</source>
        <translation>半径更小的模型将被拒绝。</translation>
    </message>
    <message>
        <source>Maximum radius</source>
        <translation>最大半径</translation>
    </message>
    <message>
        <source>Models with a larger radius are rejected.</source>
        <translation>半径更大的模型将被拒绝。</translation>
    </message>
    <message>
        <source>Normal neighbours</source>
        <translation>法向量邻点数</translation>
    </message>
    <message>
        <source>Neighbours for the normals of the sampled points when the cloud has no normals.</source>
        <translation>点云没有法向量时，为采样点估计法向量所用的邻点数。</translation>
    </message>
    <message>
        <source>Seed of the random sampling; the same seed gives the same model.</source>
        <translation>随机采样的种子；相同的种子得到相同的模型。</translation>
    </message>
    <message>
        <source>Points closer than this belong to the same block; 0 = 4.5 x the surfaces&apos; point spacing.</source>
        <translation>距离小于此值的点属于同一块；0 表示各表面点间距的 4.5 倍。</translation>
    </message>
    <message>
        <source>How many planes to extract one after another, each from the points the earlier ones left; each gets its own id.</source>
        <translation type="vanished">依次提取的平面数量，每个平面都从前面剩下的点中提取；每个平面有自己的编号。</translation>
    </message>
    <message>
        <source>A second or later plane with fewer inliers ends the search.</source>
        <translation type="vanished">第二个或之后的平面若内点少于此数，则结束搜索。</translation>
    </message>
    <message>
        <source>RANSAC cone</source>
        <translation>RANSAC 圆锥</translation>
    </message>
    <message>
        <source>Finds cones (calibration blocks&apos; cones, nozzles, countersinks) from points and their normals and keeps their points or the other points.</source>
        <translation>根据点及其法线查找圆锥（标定块的圆锥、喷嘴、沉孔），保留其上的点或其余的点。</translation>
    </message>
    <message>
        <source>Minimum half-angle</source>
        <translation>最小半锥角</translation>
    </message>
    <message>
        <source>Cones with a smaller half-angle are rejected (near 0 a cone is a cylinder).</source>
        <translation>半锥角更小的圆锥被舍弃（接近 0 时圆锥即圆柱）。</translation>
    </message>
    <message>
        <source>Maximum half-angle</source>
        <translation>最大半锥角</translation>
    </message>
    <message>
        <source>Cones with a larger half-angle are rejected (near 90 a cone is a plane).</source>
        <translation>半锥角更大的圆锥被舍弃（接近 90 时圆锥即平面）。</translation>
    </message>
    <message>
        <source>Exposure</source>
        <translation>曝光</translation>
    </message>
    <message>
        <source>Exposure relative to a normal capture (seed 004&apos;s high grey-expectation capture is about 2-2.5: the plates saturate, the seam stays dark).</source>
        <translation>相对于正常采集的曝光（seed 004 的高灰度期望采集约为 2–2.5：钢板饱和，焊缝保持暗色）。</translation>
    </message>
    <message>
        <source>Lamp offset</source>
        <translation>灯偏移</translation>
    </message>
    <message>
        <source>Distance of the point lamp from the camera centre, towards the image&apos;s top left.</source>
        <translation>点光源到相机中心的距离，朝图像左上方。</translation>
    </message>
    <message>
        <source>Ambient light</source>
        <translation>环境光</translation>
    </message>
    <message>
        <source>Share of the light that reaches every surface, shadowed or not.</source>
        <translation>到达每个表面的光的比例，无论是否处于阴影中。</translation>
    </message>
    <message>
        <source>Specular strength</source>
        <translation>镜面反射强度</translation>
    </message>
    <message>
        <source>Height of the Blinn-Phong lobe on the metal (pipes, plates, beads).</source>
        <translation>金属（管道、钢板、焊道）上 Blinn-Phong 高光瓣的高度。</translation>
    </message>
    <message>
        <source>Shininess</source>
        <translation>光泽度</translation>
    </message>
    <message>
        <source>Blinn-Phong exponent: higher is a smaller, sharper highlight.</source>
        <translation>Blinn-Phong 指数：越高，高光越小越锐利。</translation>
    </message>
    <message>
        <source>Texture</source>
        <translation>纹理</translation>
    </message>
    <message>
        <source>Amplitude of the albedo&apos;s noise texture (mill scale, stains).</source>
        <translation>反照率噪声纹理（氧化皮、污渍）的幅度。</translation>
    </message>
    <message>
        <source>Scratches</source>
        <translation>划痕</translation>
    </message>
    <message>
        <source>Density and contrast of brushing streaks and scratches on the metal.</source>
        <translation>金属上打磨纹和划痕的密度和对比度。</translation>
    </message>
    <message>
        <source>Seam contrast</source>
        <translation>焊缝对比度</translation>
    </message>
    <message>
        <source>How much darker the seam band is than the metal beside it (negative: brighter, a polished bead).</source>
        <translation>焊缝带比旁边金属暗多少（负值：更亮，即抛光的焊道）。</translation>
    </message>
    <message>
        <source>Shadows</source>
        <translation>阴影</translation>
    </message>
    <message>
        <source>Cast shadows from the lamp.</source>
        <translation>灯光投射的阴影。</translation>
    </message>
    <message>
        <source>Vignetting</source>
        <translation>暗角</translation>
    </message>
    <message>
        <source>Share of the brightness lost at the image corners.</source>
        <translation>图像角落损失的亮度比例。</translation>
    </message>
    <message>
        <source>Read noise</source>
        <translation>读出噪声</translation>
    </message>
    <message>
        <source>Standard deviation of the Gaussian noise added to every pixel.</source>
        <translation>添加到每个像素的高斯噪声的标准差。</translation>
    </message>
    <message>
        <source>Shot noise</source>
        <translation>散粒噪声</translation>
    </message>
    <message>
        <source>Variance of the photon noise per grey value (variance = this x value).</source>
        <translation>每个灰度值的光子噪声方差（方差 = 此值 x 灰度值）。</translation>
    </message>
    <message>
        <source>Motion blur</source>
        <translation>运动模糊</translation>
    </message>
    <message>
        <source>Length of the motion blur during the exposure; 0 = none.</source>
        <translation>曝光期间运动模糊的长度；0 = 无。</translation>
    </message>
    <message>
        <source>Motion blur direction</source>
        <translation>运动模糊方向</translation>
    </message>
    <message>
        <source>Direction of the motion in the image, from +u towards +v.</source>
        <translation>图像中运动的方向，从 +u 转向 +v。</translation>
    </message>
    <message>
        <source>Radial distortion k1</source>
        <translation>径向畸变 k1</translation>
    </message>
    <message>
        <source>OpenCV&apos;s k1 of the frame&apos;s lens (written to the YAML); 0 = an ideal pinhole, as the scan&apos;s camera.</source>
        <translation>该帧镜头的 OpenCV k1（写入 YAML）；0 = 理想针孔相机，与扫描的相机相同。</translation>
    </message>
    <message>
        <source>Radial distortion k2</source>
        <translation>径向畸变 k2</translation>
    </message>
    <message>
        <source>OpenCV&apos;s k2 of the frame&apos;s lens.</source>
        <translation>该帧镜头的 OpenCV k2。</translation>
    </message>
    <message>
        <source>Stereo baseline</source>
        <translation>立体基线</translation>
    </message>
    <message>
        <source>Distance between the two cameras of a stereo pair, placed either side of the scan&apos;s camera along its x axis.</source>
        <translation>立体相机对中两台相机之间的距离，沿扫描相机的 x 轴分置两侧。</translation>
    </message>
    <message>
        <source>Stereo toe-in</source>
        <translation>立体内倾角</translation>
    </message>
    <message>
        <source>Angle by which the two cameras of a pair turn towards each other (half each).</source>
        <translation>相机对中两台相机相向转动的角度（各占一半）。</translation>
    </message>
    <message>
        <source>Rendered frame</source>
        <translation>渲染帧</translation>
    </message>
    <message>
        <source>A grey image of the simulated part from the scan&apos;s camera, with its organised cloud, pixel labels and the seams in 3-D and in pixels.</source>
        <translation>从扫描相机看到的模拟工件灰度图像，附带有序点云、像素标签以及三维和像素中的焊缝。</translation>
    </message>
    <message>
        <source>Root gap at the end</source>
        <translation>末端根部间隙</translation>
    </message>
    <message>
        <source>Root gap at the groove&apos;s far end; it changes linearly from root_gap_mm, so the width and area vary along the groove.</source>
        <translation>坡口远端的根部间隙；它从 root_gap_mm 线性变化，因此宽度和面积沿坡口变化。</translation>
    </message>
    <message>
        <source>Curve amplitude</source>
        <translation>弯曲幅度</translation>
    </message>
    <message>
        <source>Sideways amplitude of the groove&apos;s centre line (one sine period over its length).</source>
        <translation>坡口中心线的侧向幅度（全长一个正弦周期）。</translation>
    </message>
    <message>
        <source>Seam path</source>
        <translation>焊缝路径</translation>
    </message>
    <message>
        <source>straight or s_curve (one sine period over the seam&apos;s length).</source>
        <translation>straight 或 s_curve（焊缝全长一个正弦周期）。</translation>
    </message>
    <message>
        <source>Width of the gap between the two plates&apos; edges.</source>
        <translation>两块钢板边缘之间的间隙宽度。</translation>
    </message>
    <message>
        <source>S amplitude</source>
        <translation>S 幅度</translation>
    </message>
    <message>
        <source>Sideways amplitude of the S-shaped seam.</source>
        <translation>S 形焊缝的侧向幅度。</translation>
    </message>
    <message>
        <source>Seam length</source>
        <translation>焊缝长度</translation>
    </message>
    <message>
        <source>Length of the plates along the seam.</source>
        <translation>钢板沿焊缝方向的长度。</translation>
    </message>
    <message>
        <source>Width of each plate, from the seam outwards.</source>
        <translation>每块钢板从焊缝向外的宽度。</translation>
    </message>
    <message>
        <source>Plate thickness</source>
        <translation>板厚</translation>
    </message>
    <message>
        <source>Thickness of both plates.</source>
        <translation>两块钢板的厚度。</translation>
    </message>
    <message>
        <source>Axis angle</source>
        <translation>轴线夹角</translation>
    </message>
    <message>
        <source>Angle between the two pipes&apos; axes (90 = orthogonal; less = oblique).</source>
        <translation>两根管道轴线之间的夹角（90 = 正交；更小 = 斜交）。</translation>
    </message>
    <message>
        <source>Axis offset</source>
        <translation>轴线偏距</translation>
    </message>
    <message>
        <source>Distance between the two axes along their common perpendicular (0 = they meet); |offset| + branch radius &lt;= main radius.</source>
        <translation>两轴线沿公垂线的距离（0 = 相交）；|偏距| + 支管半径 &lt;= 主管半径。</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>类型</translation>
    </message>
    <message>
        <source>orthogonal, oblique, offset or oblique_offset, checked against the axis angle and offset; auto = whichever they make.</source>
        <translation>orthogonal、oblique、offset 或 oblique_offset，按轴线夹角和偏距检查；auto = 由二者决定。</translation>
    </message>
    <message>
        <source>Seam width</source>
        <translation>焊缝宽度</translation>
    </message>
    <message>
        <source>Width of the seam along the intersection in the image (0.3-0.5 for seed 004&apos;s saddle-shaped narrow butt seam).</source>
        <translation>图像中沿相贯线的焊缝宽度（seed 004 的马鞍形窄对接焊缝为 0.3–0.5）。</translation>
    </message>
    <message>
        <source>Seam from one frame</source>
        <translation>单帧焊缝</translation>
    </message>
    <message>
        <source>Edges, edge chains and lifting to 3-D through the organised cloud (seed 001 §4.1-4.2).</source>
        <translation>边缘、边缘链以及通过有序点云提升到三维（seed 001 §4.1–4.2）。</translation>
    </message>
    <message>
        <source>default: the seam point where two lines fitted to the depth profile meet; paper001: the deepest pixel of the profile.</source>
        <translation>default：深度剖面上拟合的两条直线的交点为焊缝点；paper001：剖面最深的像素。</translation>
    </message>
    <message>
        <source>Smoothing</source>
        <translation>平滑</translation>
    </message>
    <message>
        <source>Standard deviation of the Gaussian smoothing (0 = none).</source>
        <translation>高斯平滑的标准差（0 = 无）。</translation>
    </message>
    <message>
        <source>Lower gradient threshold</source>
        <translation>梯度下阈值</translation>
    </message>
    <message>
        <source>Hysteresis lower threshold on the Sobel magnitude (seed 001: 10).</source>
        <translation>Sobel 幅值的滞后下阈值（seed 001：10）。</translation>
    </message>
    <message>
        <source>Upper gradient threshold</source>
        <translation>梯度上阈值</translation>
    </message>
    <message>
        <source>Hysteresis upper threshold (seed 001: 20).</source>
        <translation>滞后上阈值（seed 001：20）。</translation>
    </message>
    <message>
        <source>Link distance x</source>
        <translation>连接距离 x</translation>
    </message>
    <message>
        <source>Largest column difference of linked edge pixels (seed 001: 2).</source>
        <translation>相连边缘像素的最大列差（seed 001：2）。</translation>
    </message>
    <message>
        <source>Link distance y</source>
        <translation>连接距离 y</translation>
    </message>
    <message>
        <source>Largest row difference of linked edge pixels (seed 001: 2).</source>
        <translation>相连边缘像素的最大行差（seed 001：2）。</translation>
    </message>
    <message>
        <source>Link angle</source>
        <translation>连接角度</translation>
    </message>
    <message>
        <source>Gradient directions of linked pixels differ by less (seed 001: 60).</source>
        <translation>相连像素的梯度方向之差小于此值（seed 001：60）。</translation>
    </message>
    <message>
        <source>Shortest chain</source>
        <translation>最短链</translation>
    </message>
    <message>
        <source>Chains with fewer pixels are noise.</source>
        <translation>像素更少的链视为噪声。</translation>
    </message>
    <message>
        <source>Profile length</source>
        <translation>剖面长度</translation>
    </message>
    <message>
        <source>Length of the segment across each edge pixel along which the depth profile is read.</source>
        <translation>横跨每个边缘像素读取深度剖面的线段长度。</translation>
    </message>
    <message>
        <source>Largest depth step</source>
        <translation>最大深度跳变</translation>
    </message>
    <message>
        <source>A larger jump between neighbouring profile points is a silhouette, not a seam.</source>
        <translation>相邻剖面点之间更大的跳变是轮廓，不是焊缝。</translation>
    </message>
    <message>
        <source>Smallest groove turn</source>
        <translation>最小坡口转角</translation>
    </message>
    <message>
        <source>The two faces of a groove turn by at least this.</source>
        <translation>坡口的两个面至少转过此角度。</translation>
    </message>
    <message>
        <source>Smallest face angle</source>
        <translation>最小面角</translation>
    </message>
    <message>
        <source>Each face of a groove makes at least this angle with the viewing rays.</source>
        <translation>坡口的每个面与视线至少成此角度。</translation>
    </message>
    <message>
        <source>Seam chain share</source>
        <translation>焊缝链比例</translation>
    </message>
    <message>
        <source>A seam chain has at least this share of its pixels on a groove.</source>
        <translation>焊缝链至少有此比例的像素位于坡口上。</translation>
    </message>
    <message>
        <source>Longest interpolation</source>
        <translation>最长插值</translation>
    </message>
    <message>
        <source>Longest run of chain pixels without a seam point that is interpolated along the chain.</source>
        <translation>沿链插值的、没有焊缝点的链像素的最长连续段。</translation>
    </message>
    <message>
        <source>Largest deviation</source>
        <translation>最大偏差</translation>
    </message>
    <message>
        <source>A seam point farther than this from the median of its neighbours along the chain (15 px either side) is dropped.</source>
        <translation>距其沿链邻点（两侧各 15 px）中位数超过此值的焊缝点被丢弃。</translation>
    </message>
    <message>
        <source>Largest gap</source>
        <translation>最大间隙</translation>
    </message>
    <message>
        <source>Only the longest run of seam points without a gap over this is fitted.</source>
        <translation>只拟合没有超过此间隙的最长焊缝点连续段。</translation>
    </message>
    <message>
        <source>Output spacing</source>
        <translation>输出间距</translation>
    </message>
    <message>
        <source>Distance between the output points along the curve.</source>
        <translation>曲线上输出点之间的距离。</translation>
    </message>
    <message>
        <source>Default (no hand-set ranges)</source>
        <translation>默认（无手工设定范围）</translation>
    </message>
    <message>
        <source>Seed 002 pipeline (for comparison)</source>
        <translation type="vanished">seed 002 流程（用于对比）</translation>
    </message>
    <message>
        <source>Vendor (KUKA, Fanuc, Yaskawa)</source>
        <translation>厂商（KUKA、Fanuc、Yaskawa）</translation>
    </message>
    <message>
        <source>Paper (seed 003)</source>
        <translation type="vanished">论文 (seed 003)</translation>
    </message>
    <message>
        <source>Origin PA, X towards PB, Z = (PB−PA) × (PC−PA), Y = Z × X: the robot&apos;s three-point user frame.</source>
        <translation>原点 PA，X 指向 PB，Z = (PB−PA) × (PC−PA)，Y = Z × X：机器人的三点用户坐标系。</translation>
    </message>
    <message>
        <source>Z = (PC−PA) × (PB−PA), as seed 003 writes it: the vendor frame turned 180° about X (Z and Y flipped).</source>
        <translation>Z = (PC−PA) × (PB−PA)，按 seed 003 的写法：厂商坐标系绕 X 旋转 180°（Z 和 Y 反向）。</translation>
    </message>
    <message>
        <source>Pipe intersection</source>
        <translation>管道相贯</translation>
    </message>
    <message>
        <source>Both pipes fitted, the intersection curve, the seam and the torch path round it.</source>
        <translation>拟合两根管道，求相贯线、焊缝及绕其一周的焊枪路径。</translation>
    </message>
    <message>
        <source>Default (any kind, local normals corrected)</source>
        <translation>默认（任意类型，局部法向经校正）</translation>
    </message>
    <message>
        <source>Seed 001 (orthogonal, plane normals; for comparison)</source>
        <translation type="vanished">Seed 001（正交，平面法向；用于对比）</translation>
    </message>
    <message>
        <source>default: the general intersection curve of any kind, torch normals from the local points corrected by the pipes&apos; curvature; paper001: seed 001&apos;s Eqs. 4-7 (orthogonal pipes only) and the local points&apos; plane normals.</source>
        <translation>default：任意类型的一般相贯线，焊枪法向取自局部点并按管道曲率校正；paper001：seed 001 的式 4-7（仅正交管道）及局部点的平面法向。</translation>
    </message>
    <message>
        <source>Orthogonal within</source>
        <translation>正交容差</translation>
    </message>
    <message>
        <source>Axes this close to 90 deg make an orthogonal intersection, further an oblique one.</source>
        <translation>轴线夹角与 90 度相差在此范围内为正交相贯，超出则为斜交。</translation>
    </message>
    <message>
        <source>Offset from</source>
        <translation>偏置阈值</translation>
    </message>
    <message>
        <source>Axes further apart than this make an offset intersection.</source>
        <translation>两轴线距离大于此值为偏置相贯。</translation>
    </message>
    <message>
        <source>Seam band</source>
        <translation>焊缝带宽</translation>
    </message>
    <message>
        <source>Points within this distance of the model curve, on each pipe, place the observed seam and its normals.</source>
        <translation>每根管道上距模型曲线此距离内的点用于确定观测焊缝及其法向。</translation>
    </message>
    <message>
        <source>Seam sampling</source>
        <translation>焊缝采样间距</translation>
    </message>
    <message>
        <source>Spacing of the model curve&apos;s samples where the seam is observed.</source>
        <translation>观测焊缝时模型曲线采样点的间距。</translation>
    </message>
    <message>
        <source>Control points of the closed cubic B-spline through the seam (seed 001: 10 for an open seam).</source>
        <translation>穿过焊缝的闭合三次 B 样条的控制点数（seed 001：开放焊缝为 10）。</translation>
    </message>
    <message>
        <source>Interpolated poses</source>
        <translation>插值位姿数</translation>
    </message>
    <message>
        <source>Poses between neighbouring key frames: B-spline positions, Squad orientations (seed 001 §5: 10).</source>
        <translation>相邻关键帧之间的位姿数：位置用 B 样条，姿态用 Squad（seed 001 §5：10）。</translation>
    </message>
    <message>
        <source>Largest torch step</source>
        <translation>最大焊枪步进角</translation>
    </message>
    <message>
        <source>Key frames are added until the torch axis turns by no more than this between neighbouring poses (seed 001 §5.1: 0.2).</source>
        <translation>不断增加关键帧，直到相邻位姿间焊枪轴的转角不超过此值（seed 001 §5.1：0.2）。</translation>
    </message>
    <message>
        <source>Overlap</source>
        <translation>搭接</translation>
    </message>
    <message>
        <source>The closed weld runs on past its start by this angle round the branch.</source>
        <translation>闭合焊缝绕支管越过起点继续焊接的角度。</translation>
    </message>
    <message>
        <source>Angle of the torch from the main pipe towards the branch; 0 = on the bisector of the two surfaces.</source>
        <translation>焊枪从主管向支管的角度；0 = 两表面的角平分线上。</translation>
    </message>
    <message>
        <source>Groove planning</source>
        <translation>坡口规划</translation>
    </message>
    <message>
        <source>The groove&apos;s sections, its feature points Pt1-Pt4 and a multi-layer, multi-bead torch path with the travel speed following the groove&apos;s area.</source>
        <translation>坡口的截面、特征点 Pt1-Pt4，以及多层多道焊枪路径，焊接速度随坡口面积变化。</translation>
    </message>
    <message>
        <source>Default (robust line fits, ray-projected ends)</source>
        <translation>默认（稳健直线拟合，沿视线投影的端点）</translation>
    </message>
    <message>
        <source>Seed 003 (improved RANSAC, polynomials; for comparison)</source>
        <translation type="vanished">Seed 003（改进 RANSAC、多项式；用于对比）</translation>
    </message>
    <message>
        <source>default: B-spline centreline re-centred on the sections, robust fits of the four lines (the bevels from a RANSAC start), the bevels&apos; ends on the points moved along their rays, cross-validated smoothing, the layout per section; paper003: seed 003&apos;s cubic centreline, improved RANSAC, 7th-order polynomials and the affine-mapped planar model.</source>
        <translation>default：B 样条中心线并按截面重新居中，四条直线稳健拟合（坡口面以 RANSAC 为起点），坡口端点取沿视线移动后的点，交叉验证平滑，逐截面布置；paper003：Seed 003 的三次中心线、改进 RANSAC、7 阶多项式及仿射映射的平面模型。</translation>
    </message>
    <message>
        <source>Points this close to the plates&apos; top plane are its inliers.</source>
        <translation>距板材上表面平面不超过此距离的点为其内点。</translation>
    </message>
    <message>
        <source>Section spacing</source>
        <translation>截面间距</translation>
    </message>
    <message>
        <source>Arc length between neighbouring cutting planes (seed 003: 2).</source>
        <translation>相邻截平面之间的弧长（Seed 003：2）。</translation>
    </message>
    <message>
        <source>Section slab</source>
        <translation>截面厚度</translation>
    </message>
    <message>
        <source>Thickness of the slab of points around each cutting plane that makes its profile (at most the section spacing uses each point once).</source>
        <translation>每个截平面周围构成其截面轮廓的点层厚度（不超过截面间距时每个点只用一次）。</translation>
    </message>
    <message>
        <source>Opening at least</source>
        <translation>最小开口角</translation>
    </message>
    <message>
        <source>A section whose bevels open less than this is rejected (seed 003: 45 - 5).</source>
        <translation>坡口开口角小于此值的截面被剔除（Seed 003：45 - 5）。</translation>
    </message>
    <message>
        <source>Opening at most</source>
        <translation>最大开口角</translation>
    </message>
    <message>
        <source>A section whose bevels open more than this is rejected (seed 003: 45 + 5).</source>
        <translation>坡口开口角大于此值的截面被剔除（Seed 003：45 + 5）。</translation>
    </message>
    <message>
        <source>Depth at least</source>
        <translation>最小深度</translation>
    </message>
    <message>
        <source>A shallower section is rejected (seed 003: 8); points deeper than the largest depth are not the groove&apos;s.</source>
        <translation>更浅的截面被剔除（Seed 003：8）；深于最大深度的点不属于坡口。</translation>
    </message>
    <message>
        <source>Depth at most</source>
        <translation>最大深度</translation>
    </message>
    <message>
        <source>A deeper section is rejected (seed 003: 12).</source>
        <translation>更深的截面被剔除（Seed 003：12）。</translation>
    </message>
    <message>
        <source>Width at most</source>
        <translation>最大宽度</translation>
    </message>
    <message>
        <source>A section wider than this at the top (Pt1 to Pt4) is rejected.</source>
        <translation>顶部（Pt1 到 Pt4）宽于此值的截面被剔除。</translation>
    </message>
    <message>
        <source>Smoothing window</source>
        <translation>平滑窗口</translation>
    </message>
    <message>
        <source>Sections each side in the local regression that smooths the feature points along the seam; 0 = chosen by cross-validation (default method only).</source>
        <translation>沿焊缝平滑特征点的局部回归中每侧的截面数；0 = 由交叉验证选取（仅默认方法）。</translation>
    </message>
    <message>
        <source>Standard bead area</source>
        <translation>标准焊道面积</translation>
    </message>
    <message>
        <source>Cross-section of one bead at the standard speed (seed 003: 13.0 mm2 at 200 A, 22 V, 6.0 mm/s); sets the number of beads.</source>
        <translation>标准速度下单道焊道的截面积（Seed 003：200 A、22 V、6.0 mm/s 时 13.0 mm2）；决定焊道数。</translation>
    </message>
    <message>
        <source>Layers</source>
        <translation>层数</translation>
    </message>
    <message>
        <source>Layers of beads; 0 = from the groove&apos;s area (layer k holding about k beads).</source>
        <translation>焊道层数；0 = 由坡口面积确定（第 k 层约 k 道）。</translation>
    </message>
    <message>
        <source>Beads per layer</source>
        <translation>每层焊道数</translation>
    </message>
    <message>
        <source>The layout, root first, e.g. 1,2,3 (seed 003: 3 layers, 6 passes); empty = from the area and the layers.</source>
        <translation>焊道布置，从根部开始，例如 1,2,3（Seed 003：3 层 6 道）；留空 = 由面积和层数确定。</translation>
    </message>
    <message>
        <source>Torch angle</source>
        <translation>焊枪角度</translation>
    </message>
    <message>
        <source>Rotation of the torch about the seam from each bead&apos;s axis (seed 003: alpha = 10).</source>
        <translation>焊枪绕焊缝相对于各焊道轴线的转角（Seed 003：alpha = 10）。</translation>
    </message>
    <message>
        <source>Travel speed of a standard bead (seed 003: 6.0 mm/s).</source>
        <translation>标准焊道的焊接速度（Seed 003：6.0 mm/s）。</translation>
    </message>
    <message>
        <source>Compensate beyond</source>
        <translation>补偿阈值</translation>
    </message>
    <message>
        <source>The speed changes where a bead&apos;s area departs from the standard one by more than this fraction.</source>
        <translation>焊道面积偏离标准值超过此比例时调整速度。</translation>
    </message>
    <message>
        <source>Slowest</source>
        <translation>最慢</translation>
    </message>
    <message>
        <source>The process&apos; slowest travel speed.</source>
        <translation>工艺允许的最慢焊接速度。</translation>
    </message>
    <message>
        <source>Fastest</source>
        <translation>最快</translation>
    </message>
    <message>
        <source>The process&apos; fastest travel speed.</source>
        <translation>工艺允许的最快焊接速度。</translation>
    </message>
    <message>
        <source>Groove depth at the end</source>
        <translation>末端坡口深度</translation>
    </message>
    <message>
        <source>Bevel depth at the groove&apos;s far end; it changes linearly from depth_mm (0: the same depth all along).</source>
        <translation>坡口远端的坡口深度；从 depth_mm 线性变化（0：全程深度相同）。</translation>
    </message>
    <message>
        <source>Match to CAD</source>
        <translation>匹配 CAD</translation>
    </message>
    <message>
        <source>Finds which model seam of the library an observed seam is, where the part lies, and moves the model&apos;s complete path onto it.</source>
        <translation>找出观测焊缝对应库中的哪条模型焊缝、工件所在位置，并将该模型的完整路径移到工件上。</translation>
    </message>
    <message>
        <source>Point-to-curve ICP from a global start (robust)</source>
        <translation>从全局初值出发的点到曲线 ICP（鲁棒）</translation>
    </message>
    <message>
        <source>Point-to-point ICP, model to observation (comparison)</source>
        <translation>点到点 ICP，模型到观测（对比）</translation>
    </message>
    <message>
        <source>default: the observation slid along each model&apos;s arc length for a start, then ICP on the distance to the model curve with robust weights, scored by the truncated distance; paper004: the ICP of Gao et al. (seed 004 §3.5), nearest points from the model to the observation, scored by its Dist (Eq. 26).</source>
        <translation>default：将观测沿每个模型的弧长滑动得到初值，再以到模型曲线的距离和鲁棒权重做 ICP，按截断距离评分；paper004：Gao 等人的 ICP（种子 004 §3.5），从模型到观测取最近点，按其 Dist（式 26）评分。</translation>
    </message>
    <message>
        <source>Pair distance</source>
        <translation>点对距离</translation>
    </message>
    <message>
        <source>Pairs of points farther apart than this are left out of an ICP step (seed 004&apos;s threshold on d_i).</source>
        <translation>相距超过此值的点对不参与 ICP 的一步（种子 004 对 d_i 的阈值）。</translation>
    </message>
    <message>
        <source>Inlier distance</source>
        <translation>内点距离</translation>
    </message>
    <message>
        <source>An observed point this close to the matched model is an inlier; farther ones count as this distance in the score.</source>
        <translation>与匹配模型距离在此范围内的观测点为内点；更远的点在评分中按此距离计。</translation>
    </message>
    <message>
        <source>Iterations</source>
        <translation>迭代次数</translation>
    </message>
    <message>
        <source>The most ICP iterations per model.</source>
        <translation>每个模型最多的 ICP 迭代次数。</translation>
    </message>
    <message>
        <source>Tolerance</source>
        <translation>容差</translation>
    </message>
    <message>
        <source>ICP stops when a step moves no point farther than this (paper004: when the pairs&apos; RMS error falls below it).</source>
        <translation>当一步中没有点移动超过此值时 ICP 停止（paper004：当点对的均方根误差低于此值时）。</translation>
    </message>
    <message>
        <source>Starts</source>
        <translation>初值数</translation>
    </message>
    <message>
        <source>The best placements along each model&apos;s length that ICP starts from (default method).</source>
        <translation>ICP 从每个模型长度方向上最好的若干位置出发（default 方法）。</translation>
    </message>
    <message>
        <source>Seen from the front</source>
        <translation>从正面观测</translation>
    </message>
    <message>
        <source>Leave out placements that would have the camera see the seam from behind the part (the model&apos;s torch approach pointing at the camera); turn off when the observed seam is not in a camera frame.</source>
        <translation>舍弃会让相机从工件背面看到焊缝的位置（模型的焊枪接近方向指向相机）；观测焊缝不在相机坐标系中时请关闭。</translation>
    </message>
    <message>
        <source>Ambiguity margin</source>
        <translation>歧义裕度</translation>
    </message>
    <message>
        <source>A second model whose score is within this fraction of the best one&apos;s is reported as an ambiguous match.</source>
        <translation>若第二个模型的评分与最佳评分相差在此比例之内，则报告为歧义匹配。</translation>
    </message>
    <message>
        <source>The field to cut: x, y, z, intensity, r, g, b, normal_x/y/z, label or distance.</source>
        <translation>要裁剪的字段：x、y、z、intensity、r、g、b、normal_x/y/z、label 或 distance。</translation>
    </message>
    <message>
        <source>Model seam from a plan</source>
        <translation>由计划生成的模型焊缝</translation>
    </message>
    <message>
        <source>A library model made from an earlier plan&apos;s first arc weld.</source>
        <translation>由先前计划的第一条电弧焊缝生成的库模型。</translation>
    </message>
    <message>
        <source>How far the plan&apos;s tool centre point is from the seam, up the torch axis: the model&apos;s seam is that far along the tool&apos;s Z from each pose.</source>
        <translation>计划的工具中心点沿焊枪轴向上离焊缝的距离：模型焊缝位于每个位姿沿工具 Z 轴该距离处。</translation>
    </message>
    <message>
        <source>Tack welds</source>
        <translation>定位焊</translation>
    </message>
    <message>
        <source>Tack welds holding the rib on its far side: this many short fillets (10 mm long, 3 mm legs) spread along the joint.</source>
        <translation>在筋板背面固定筋板的定位焊：沿接头均匀分布的这么多段短角焊缝（长 10 mm，焊脚 3 mm）。</translation>
    </message>
    <message>
        <source>Second part</source>
        <translation>第二个工件</translation>
    </message>
    <message>
        <source>Another plate in view, 10 mm beside the base plate&apos;s far edge: as long as the weld, 60 mm wide and 6 mm thicker, on the same table.</source>
        <translation>视野中的另一块板，位于底板远侧边缘旁 10 mm：与焊缝等长，宽 60 mm，厚 6 mm 以上，放在同一张工作台上。</translation>
    </message>
    <message>
        <source>Seam from a stereo pair</source>
        <translation>由立体图像对求焊缝</translation>
    </message>
    <message>
        <source>Rectification, edge chains, sparse NCC matching along the rows, triangulation, point filtering and a B-spline (seed 004 §3).</source>
        <translation>立体校正、边缘链、沿行的稀疏 NCC 匹配、三角测量、点云滤波和 B 样条拟合（种子论文 004 §3）。</translation>
    </message>
    <message>
        <source>default: matches off the chain&apos;s median disparity dropped, the dark line&apos;s centre triangulated; paper004: seed 004&apos;s rules (lowest cost per row of a chain, each right pixel once).</source>
        <translation>default：偏离边缘链视差中值的匹配被剔除，对暗线中心进行三角测量；paper004：种子论文 004 的规则（链在每一行只保留代价最低者，每个右图像素只用一次）。</translation>
    </message>
    <message>
        <source>Nearest depth</source>
        <translation>最近深度</translation>
    </message>
    <message>
        <source>The seam is no nearer to the left camera than this: the largest disparity searched.</source>
        <translation>焊缝到左相机的距离不小于此值：即搜索的最大视差。</translation>
    </message>
    <message>
        <source>Farthest depth</source>
        <translation>最远深度</translation>
    </message>
    <message>
        <source>The seam is no farther from the left camera than this: the smallest disparity searched.</source>
        <translation>焊缝到左相机的距离不大于此值：即搜索的最小视差。</translation>
    </message>
    <message>
        <source>Matching window</source>
        <translation>匹配窗口</translation>
    </message>
    <message>
        <source>Side of the square window of the NCC (seed 004 Eq. 7); an even value is taken one larger.</source>
        <translation>NCC 正方形窗口的边长（种子论文 004 式 7）；偶数值会加一。</translation>
    </message>
    <message>
        <source>Smallest correlation</source>
        <translation>最小相关系数</translation>
    </message>
    <message>
        <source>A best match with a lower NCC is no match.</source>
        <translation>NCC 低于此值的最佳匹配视为无匹配。</translation>
    </message>
    <message>
        <source>Left-right tolerance</source>
        <translation>左右一致性容差</translation>
    </message>
    <message>
        <source>The right pixel&apos;s best match back in the left image lies at most this far from the left pixel.</source>
        <translation>右图像素在左图中的最佳反向匹配与原左图像素的距离不超过此值。</translation>
    </message>
    <message>
        <source>Seam line width</source>
        <translation>焊缝线宽度</translation>
    </message>
    <message>
        <source>The seam&apos;s dark line is narrower than this along an image row.</source>
        <translation>焊缝暗线沿图像行的宽度小于此值。</translation>
    </message>
    <message>
        <source>Seam line contrast</source>
        <translation>焊缝线对比度</translation>
    </message>
    <message>
        <source>The row&apos;s grey value rises by at least this on both sides of the seam&apos;s dark line.</source>
        <translation>图像行的灰度值在焊缝暗线两侧至少升高此值。</translation>
    </message>
    <message>
        <source>Largest disparity deviation</source>
        <translation>最大视差偏差</translation>
    </message>
    <message>
        <source>default: a match farther than this from the median disparity of its neighbours along the chain is dropped.</source>
        <translation>default：与链上相邻像素视差中值之差大于此值的匹配被剔除。</translation>
    </message>
    <message>
        <source>Clutter objects</source>
        <translation>杂物</translation>
    </message>
    <message>
        <source>Clamps and fixtures painted into the image (bars with a bolt head, and round fixtures), each with its cast shadow; about half lie across the seam and hide it there (labelled background). The organised cloud does not see them.</source>
        <translation>绘入图像的夹具和工装（带螺栓头的压条和圆形夹具），各带其投影；约一半横跨焊缝并在该处将其遮挡（标注为背景）。有序点云看不到它们。</translation>
    </message>
    <message>
        <source>Spatter dots</source>
        <translation>飞溅点</translation>
    </message>
    <message>
        <source>Bright and dark spatter dots (1-3 px) painted into the image, most of them near the seam; the labels under them do not change.</source>
        <translation>绘入图像的亮、暗飞溅点（1–3 px），大多靠近焊缝；其下的标注不变。</translation>
    </message>
    <message>
        <source>Glare spots</source>
        <translation>反光斑</translation>
    </message>
    <message>
        <source>Elongated bright reflections added to the image (up to saturation); the labels under them do not change.</source>
        <translation>添加到图像中的细长亮反光（直至饱和）；其下的标注不变。</translation>
    </message>
    <message>
        <source>Cables</source>
        <translation>电缆</translation>
    </message>
    <message>
        <source>Dark curved cables or hoses (4-16 px thick) painted across the image, a seam-like distractor; they hide what lies under them (labelled background).</source>
        <translation>横穿图像绘制的深色弯曲电缆或软管（4–16 px 粗），是类似焊缝的干扰物；它们遮挡其下的内容（标注为背景）。</translation>
    </message>
    <message>
        <source>Weld segmentation network</source>
        <translation>焊缝分割网络</translation>
    </message>
    <message>
        <source>The weld&apos;s pixels found by a small U-Net trained on rendered frames (seed 003 §2.1), its region of interest and confidence.</source>
        <translation>由在渲染帧上训练的小型 U-Net 找到的焊缝像素（seed 003 §2.1），及其感兴趣区域和置信度。</translation>
    </message>
    <message>
        <source>Mask probability</source>
        <translation>掩膜概率</translation>
    </message>
    <message>
        <source>A pixel is weld where the network&apos;s probability is at least this.</source>
        <translation>网络给出的概率不低于此值的像素即为焊缝。</translation>
    </message>
    <message>
        <source>ROI margin</source>
        <translation>ROI 边距</translation>
    </message>
    <message>
        <source>The region of interest is the mask&apos;s bounding box enlarged by this share of its size on each side (seed 003: 5 %).</source>
        <translation>感兴趣区域是掩膜的外接框，每侧按其尺寸的此比例扩大（seed 003：5 %）。</translation>
    </message>
    <message>
        <source>Smallest mask part</source>
        <translation>最小掩膜部分</translation>
    </message>
    <message>
        <source>Connected parts of the mask holding less than this share of its pixels are dropped (specks of spatter or glare).</source>
        <translation>像素少于掩膜此比例的连通部分将被丢弃（飞溅或反光的斑点）。</translation>
    </message>
    <message>
        <source>Weld skeleton</source>
        <translation>焊缝骨架</translation>
    </message>
    <message>
        <source>Zhang-Suen thinning of the weld mask, its main path, smoothing, equal arc-length samples and their 3x3 median depth (seed 003 §2.1.3).</source>
        <translation>焊缝掩膜的 Zhang-Suen 细化、其主路径、平滑、等弧长采样点及其 3×3 中值深度（seed 003 §2.1.3）。</translation>
    </message>
    <message>
        <source>default: a least-squares cubic B-spline along the main path; paper003: one cubic polynomial over the normalised arc length (seed 003 §2.2.1).</source>
        <translation>default：沿主路径的最小二乘三次 B 样条；paper003：关于归一化弧长的单个三次多项式（seed 003 §2.2.1）。</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>采样点</translation>
    </message>
    <message>
        <source>Points at equal arc length along the skeleton (seed 003: 100).</source>
        <translation>沿骨架等弧长分布的点（seed 003：100）。</translation>
    </message>
    <message>
        <source>Shortest skeleton</source>
        <translation>最短骨架</translation>
    </message>
    <message>
        <source>A mask whose skeleton&apos;s main path is shorter is refused.</source>
        <translation>骨架主路径比此更短的掩膜将被拒绝。</translation>
    </message>
    <message>
        <source>Region growing and FPFH (for comparison)</source>
        <translation>区域生长与 FPFH（用于对比）</translation>
    </message>
    <message>
        <source>T-joint inspection, region growing and FPFH</source>
        <translation>T 形接头检测，区域生长与 FPFH</translation>
    </message>
    <message>
        <source>Scan to method frame</source>
        <translation>扫描到方法坐标系</translation>
    </message>
    <message>
        <source>Default</source>
        <translation>默认</translation>
    </message>
    <message>
        <source>Line clustering</source>
        <translation>直线聚类</translation>
    </message>
    <message>
        <source>Lines: pass-through field</source>
        <translation>直线法：直通滤波字段</translation>
    </message>
    <message>
        <source>Lines: pass-through minimum</source>
        <translation>直线法：直通滤波最小值</translation>
    </message>
    <message>
        <source>Lines: pass-through maximum</source>
        <translation>直线法：直通滤波最大值</translation>
    </message>
    <message>
        <source>Lines: plane threshold</source>
        <translation>直线法：平面阈值</translation>
    </message>
    <message>
        <source>Lines: plane iterations</source>
        <translation>直线法：平面迭代次数</translation>
    </message>
    <message>
        <source>Lines: line threshold</source>
        <translation>直线法：直线阈值</translation>
    </message>
    <message>
        <source>Lines: line iterations</source>
        <translation>直线法：直线迭代次数</translation>
    </message>
    <message>
        <source>Lines: outlier radius</source>
        <translation>直线法：离群点半径</translation>
    </message>
    <message>
        <source>Lines: outlier neighbours</source>
        <translation>直线法：离群点邻点数</translation>
    </message>
    <message>
        <source>Orthogonal pipes, plane normals (for comparison)</source>
        <translation>正交管道，平面法向（用于对比）</translation>
    </message>
    <message>
        <source>Improved RANSAC and polynomials (for comparison)</source>
        <translation>改进 RANSAC 与多项式（用于对比）</translation>
    </message>
    <message>
        <source>Deepest pixel</source>
        <translation>最深像素</translation>
    </message>
    <message>
        <source>NCC matching</source>
        <translation>NCC 匹配</translation>
    </message>
    <message>
        <source>Regularised cubic</source>
        <translation>正则化三次多项式</translation>
    </message>
    <message>
        <source>Z flipped (Z = (PC−PA) × (PB−PA))</source>
        <translation>Z 翻转（Z = (PC−PA) × (PB−PA)）</translation>
    </message>
    <message>
        <source>Control chart</source>
        <translation>控制图</translation>
    </message>
    <message>
        <source>A Shewhart control chart of one recorded quantity with run rules and process capability.</source>
        <translation>一个记录量的休哈特控制图，含判异规则与过程能力。</translation>
    </message>
    <message>
        <source>Chart</source>
        <translation>图表</translation>
    </message>
    <message>
        <source>Individuals and moving range</source>
        <translation>单值与移动极差</translation>
    </message>
    <message>
        <source>X-bar and R</source>
        <translation>均值与极差</translation>
    </message>
    <message>
        <source>One point per inspection; sigma from the moving range.</source>
        <translation>每次检测一个点；西格玛由移动极差求得。</translation>
    </message>
    <message>
        <source>One point per subgroup of consecutive inspections; sigma from the mean range.</source>
        <translation>每组连续检测一个点；西格玛由平均极差求得。</translation>
    </message>
    <message>
        <source>Which Shewhart chart to draw.</source>
        <translation>绘制哪种休哈特控制图。</translation>
    </message>
    <message>
        <source>Subgroup size</source>
        <translation>子组大小</translation>
    </message>
    <message>
        <source>Consecutive inspections per subgroup of the X-bar and R chart.</source>
        <translation>均值-极差图每个子组的连续检测数。</translation>
    </message>
    <message>
        <source>Run rules</source>
        <translation>判异规则</translation>
    </message>
    <message>
        <source>Nelson (8 rules)</source>
        <translation>Nelson（8 条规则）</translation>
    </message>
    <message>
        <source>Western Electric (4 rules)</source>
        <translation>Western Electric（4 条规则）</translation>
    </message>
    <message>
        <source>The rules that flag a process out of control.</source>
        <translation>标记过程失控的规则。</translation>
    </message>
    <message>
        <source>Baseline from</source>
        <translation>基线起点</translation>
    </message>
    <message>
        <source>The first chart point (1 = the oldest) of the stretch the control limits are computed from.</source>
        <translation>用于计算控制限的区段的第一个点（1 = 最早）。</translation>
    </message>
    <message>
        <source>Baseline points</source>
        <translation>基线点数</translation>
    </message>
    <message>
        <source>How many chart points the control limits come from; 0 = all from the first.</source>
        <translation>控制限取自多少个点；0 = 从起点起的全部。</translation>
    </message>
    <message>
        <source>Lower specification limit</source>
        <translation>规格下限</translation>
    </message>
    <message>
        <source>In the quantity&apos;s unit; empty = none, or the standard&apos;s when one is chosen.</source>
        <translation>以该量的单位；留空 = 无，或在选择标准时取标准的值。</translation>
    </message>
    <message>
        <source>Upper specification limit</source>
        <translation>规格上限</translation>
    </message>
    <message>
        <source>Limits from</source>
        <translation>限值来源</translation>
    </message>
    <message>
        <source>Given limits only</source>
        <translation>仅使用给定限值</translation>
    </message>
    <message>
        <source>ISO 5817 at the quality level</source>
        <translation>按质量等级的 ISO 5817</translation>
    </message>
    <message>
        <source>AWS D1.1 (statically loaded)</source>
        <translation>AWS D1.1（静载）</translation>
    </message>
    <message>
        <source>Specification limits from a weld standard&apos;s table at the level and nominal sizes (throat about the nominal throat, legs about the nominal leg).</source>
        <translation>按等级与公称尺寸取自焊接标准表格的规格限（焊喉围绕公称焊喉，焊脚围绕公称焊脚）。</translation>
    </message>
</context>
<context>
    <name>wb::PlanningPage</name>
    <message>
        <source>Planning… %1</source>
        <translation>正在规划… %1</translation>
    </message>
    <message>
        <source>Plan a steel mesh from the scan, or open a plan file.</source>
        <translation type="vanished">从扫描规划钢筋网，或打开规划文件。</translation>
    </message>
    <message>
        <source>Steel mesh from the scan</source>
        <translation type="vanished">由扫描得到的钢筋网</translation>
    </message>
    <message>
        <source>Open scan…</source>
        <translation>打开扫描…</translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>规划</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Plan file</source>
        <translation>规划文件</translation>
    </message>
    <message>
        <source>Open plan…</source>
        <translation>打开规划…</translation>
    </message>
    <message>
        <source>Save plan…</source>
        <translation>保存规划…</translation>
    </message>
    <message>
        <source>Export program…</source>
        <translation>导出程序…</translation>
    </message>
    <message>
        <source>%1 spot weld &amp;nbsp; %2 arc weld (path) &amp;nbsp; %3 upper bar &amp;nbsp; %4 lower bar &amp;nbsp; torch frame at each pose: x red, y green, z blue (towards the work); cone: the torch at the start; numbers: weld order</source>
        <translation>%1 点焊 &amp;nbsp; %2 弧焊（路径） &amp;nbsp; %3 上层钢筋 &amp;nbsp; %4 下层钢筋 &amp;nbsp; 各位姿的焊枪坐标系：x 红、y 绿、z 蓝（指向工件）；锥体：起点处的焊枪；数字：焊接顺序</translation>
    </message>
    <message>
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <source>Weld</source>
        <translation>焊缝</translation>
    </message>
    <message>
        <source>Process</source>
        <translation>工艺</translation>
    </message>
    <message>
        <source>Poses</source>
        <translation>位姿数</translation>
    </message>
    <message>
        <source>Length (mm)</source>
        <translation>长度 (mm)</translation>
    </message>
    <message>
        <source>Speed (mm/s)</source>
        <translation>速度 (mm/s)</translation>
    </message>
    <message>
        <source>Upper bar</source>
        <translation>上层钢筋</translation>
    </message>
    <message>
        <source>Lower bar</source>
        <translation>下层钢筋</translation>
    </message>
    <message>
        <source>Gap (mm)</source>
        <translation>间隙 (mm)</translation>
    </message>
    <message>
        <source>Passes</source>
        <translation>焊道数</translation>
    </message>
    <message>
        <source>P (mm)</source>
        <translation>P (mm)</translation>
    </message>
    <message>
        <source>Crossings</source>
        <translation>交叉点</translation>
    </message>
    <message>
        <source>Welds</source>
        <translation>焊缝</translation>
    </message>
    <message>
        <source>No scan: open one, or load one in the main window.</source>
        <translation>无扫描：请打开一个扫描，或在主窗口中加载。</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>（无）</translation>
    </message>
    <message>
        <source>Reading %1…</source>
        <translation>正在读取 %1…</translation>
    </message>
    <message>
        <source>No scan.</source>
        <translation>无扫描。</translation>
    </message>
    <message>
        <source>(unnamed)</source>
        <translation>（未命名）</translation>
    </message>
    <message>
        <source>Scan: %1 (%2 points)</source>
        <translation>扫描：%1（%2 个点）</translation>
    </message>
    <message>
        <source>New scan: plan it again.</source>
        <translation>新扫描：请重新规划。</translation>
    </message>
    <message>
        <source>Clouds (%1);;All files (*)</source>
        <translation>点云 (%1);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Open a scan of the mesh</source>
        <translation>打开钢筋网的扫描</translation>
    </message>
    <message>
        <source>Planning…</source>
        <translation>正在规划…</translation>
    </message>
    <message>
        <source>The scan changed while planning: plan it again.</source>
        <translation>规划期间扫描已更改：请重新规划。</translation>
    </message>
    <message>
        <source>Cancelled: the plan shown is the previous one.</source>
        <translation>已取消：显示的是之前的规划。</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>已取消。</translation>
    </message>
    <message>
        <source>No plan: %1</source>
        <translation>无规划：%1</translation>
    </message>
    <message>
        <source>%1 bars (%2 upper), %3 crossings: %4 spot, %5 arc welds (gap limit %6 mm).</source>
        <translation>%1 根钢筋（上层 %2 根），%3 个交叉点：%4 处点焊，%5 处弧焊（间隙上限 %6 mm）。</translation>
    </message>
    <message>
        <source>Plan not opened: %1</source>
        <translation>未打开规划：%1</translation>
    </message>
    <message>
        <source>%1: %2 welds in the frame &quot;%3&quot;, drawn in the scan&apos;s coordinates.</source>
        <translation>%1：坐标系“%3”中的 %2 条焊缝，按扫描坐标绘制。</translation>
    </message>
    <message>
        <source>Open plan</source>
        <translation>打开规划</translation>
    </message>
    <message>
        <source>Plans (*.json);;All files (*)</source>
        <translation>规划 (*.json);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Nothing to save: plan the mesh or open a plan first.</source>
        <translation>没有可保存的内容：请先规划钢筋网或打开规划。</translation>
    </message>
    <message>
        <source>Plan not saved: %1</source>
        <translation>未保存规划：%1</translation>
    </message>
    <message>
        <source>Plan saved to %1.</source>
        <translation>规划已保存到 %1。</translation>
    </message>
    <message>
        <source>Save plan</source>
        <translation>保存规划</translation>
    </message>
    <message>
        <source>(the planned mesh)</source>
        <translation>（已规划的钢筋网）</translation>
    </message>
    <message>
        <source>spot</source>
        <translation>点焊</translation>
    </message>
    <message>
        <source>arc</source>
        <translation>弧焊</translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>bar %1</source>
        <translation>钢筋 %1</translation>
    </message>
    <message>
        <source>weld %1 (%2)</source>
        <translation>焊缝 %1（%2）</translation>
    </message>
    <message>
        <source>Robot frame</source>
        <translation>机器人坐标系</translation>
    </message>
    <message>
        <source>Camera (no calibration)</source>
        <translation>相机（未标定）</translation>
    </message>
    <message>
        <source>Hand-eye result + shooting pose</source>
        <translation>手眼标定结果 + 拍摄位姿</translation>
    </message>
    <message>
        <source>UCS result (user frame)</source>
        <translation>UCS 结果（用户坐标系）</translation>
    </message>
    <message>
        <source>a hand-eye result (JSON)</source>
        <translation>手眼标定结果（JSON）</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>浏览…</translation>
    </message>
    <message>
        <source>Hand-eye:</source>
        <translation>手眼：</translation>
    </message>
    <message>
        <source>The shooting pose base_T_gripper: the flange in the robot base when the scan was taken, comma-separated values of the convention beside (eye-in-hand only).</source>
        <translation>拍摄位姿 base_T_gripper：扫描时法兰在机器人基坐标系中的位姿，按旁边所选约定以逗号分隔的数值（仅眼在手上）。</translation>
    </message>
    <message>
        <source>The pose convention of the shooting pose (see README: pose conventions).</source>
        <translation>拍摄位姿的位姿约定（见 README：位姿约定）。</translation>
    </message>
    <message>
        <source>Shooting pose:</source>
        <translation>拍摄位姿：</translation>
    </message>
    <message>
        <source>a UCS result with taught points (JSON)</source>
        <translation>带示教点的 UCS 结果（JSON）</translation>
    </message>
    <message>
        <source>UCS:</source>
        <translation>UCS：</translation>
    </message>
    <message>
        <source>Open a hand-eye result</source>
        <translation>打开手眼标定结果</translation>
    </message>
    <message>
        <source>Open a UCS result</source>
        <translation>打开 UCS 结果</translation>
    </message>
    <message>
        <source>Results (*.json);;All files (*)</source>
        <translation>结果 (*.json);;所有文件 (*)</translation>
    </message>
    <message>
        <source>choose a hand-eye result file.</source>
        <translation>请选择手眼标定结果文件。</translation>
    </message>
    <message>
        <source>type the shooting pose (the flange in the robot base when the scan was taken).</source>
        <translation>请输入拍摄位姿（扫描时法兰在机器人基坐标系中的位姿）。</translation>
    </message>
    <message>
        <source>hand-eye %1 (eye-in-hand) at the shooting pose %2 (%3)</source>
        <translation>手眼 %1（眼在手上），拍摄位姿 %2（%3）</translation>
    </message>
    <message>
        <source>hand-eye %1 (eye-to-hand)</source>
        <translation>手眼 %1（眼在手外）</translation>
    </message>
    <message>
        <source>choose a UCS result file.</source>
        <translation>请选择 UCS 结果文件。</translation>
    </message>
    <message>
        <source>the user frame taught in %1</source>
        <translation>%1 中示教的用户坐标系</translation>
    </message>
    <message>
        <source>The plan file is in its own frame &quot;%1&quot;: the calibration above does not apply to it.</source>
        <translation>计划文件位于其自身的坐标系“%1”：上面的标定不适用于它。</translation>
    </message>
    <message>
        <source>The plan is in the camera frame: not calibrated, a robot program would send the robot to the wrong place.</source>
        <translation>该计划位于相机坐标系：未标定，机器人程序会把机器人送到错误的位置。</translation>
    </message>
    <message>
        <source>Plans will be in the camera frame (not calibrated).</source>
        <translation>计划将位于相机坐标系（未标定）。</translation>
    </message>
    <message>
        <source>The plan is in the frame &quot;%1&quot;: %2.</source>
        <translation>该计划位于坐标系“%1”：%2。</translation>
    </message>
    <message>
        <source>Plans will be in the frame &quot;%1&quot;: %2.</source>
        <translation>计划将位于坐标系“%1”：%2。</translation>
    </message>
    <message>
        <source>Calibration not used: %1</source>
        <translation>未使用标定：%1</translation>
    </message>
    <message>
        <source>Plan a steel mesh or a pipe intersection from the scan, or open a plan file.</source>
        <translation type="vanished">根据扫描规划钢筋网或管道相贯焊缝，或打开计划文件。</translation>
    </message>
    <message>
        <source>Plan from the scan</source>
        <translation>根据扫描规划</translation>
    </message>
    <message>
        <source>Steel mesh (crossings, spot and arc welds)</source>
        <translation>钢筋网（交叉点、点焊与弧焊）</translation>
    </message>
    <message>
        <source>Pipe intersection (saddle seam round the branch)</source>
        <translation>管道相贯（绕支管的马鞍形焊缝）</translation>
    </message>
    <message>
        <source>Torch tilt from the main pipe&apos;s normal</source>
        <translation>焊枪相对主管法向的倾角</translation>
    </message>
    <message>
        <source>angle round the branch (deg)</source>
        <translation>绕支管的角度（度）</translation>
    </message>
    <message>
        <source>tilt (deg)</source>
        <translation>倾角（度）</translation>
    </message>
    <message>
        <source>Plan a pipe intersection to see the torch along the saddle.</source>
        <translation>规划管道相贯后可查看沿马鞍线的焊枪姿态。</translation>
    </message>
    <message>
        <source>Observed seam&apos;s distance to the model curve</source>
        <translation>观测焊缝到模型曲线的距离</translation>
    </message>
    <message>
        <source>distance (mm)</source>
        <translation>距离（mm）</translation>
    </message>
    <message>
        <source>Where the camera saw the seam, its distance to the fitted pipes&apos; curve.</source>
        <translation>相机看到焊缝处，焊缝到拟合管道相贯线的距离。</translation>
    </message>
    <message>
        <source>Pipe intersection</source>
        <translation>管道相贯</translation>
    </message>
    <message>
        <source>%1 arc weld (path) &amp;nbsp; %2 main pipe &amp;nbsp; %3 branch pipe &amp;nbsp; %4 model curve &amp;nbsp; %5 observed seam &amp;nbsp; torch frames: x red, y green, z blue (towards the work); cone: the torch at the start</source>
        <translation>%1 弧焊（路径） &amp;nbsp; %2 主管 &amp;nbsp; %3 支管 &amp;nbsp; %4 模型曲线 &amp;nbsp; %5 观测焊缝 &amp;nbsp; 焊枪坐标系：x 红、y 绿、z 蓝（指向工件）；圆锥：起点处的焊枪</translation>
    </message>
    <message>
        <source>Pipe intersection: %1, %2 poses round the saddle, the torch turning by at most %3° between neighbours.</source>
        <translation>管道相贯：%1，绕马鞍线 %2 个位姿，相邻位姿间焊枪转角最大 %3°。</translation>
    </message>
    <message>
        <source>(the planned pipe intersection)</source>
        <translation>（已规划的管道相贯）</translation>
    </message>
    <message>
        <source>orthogonal</source>
        <translation>正交</translation>
    </message>
    <message>
        <source>oblique</source>
        <translation>斜交</translation>
    </message>
    <message>
        <source>offset</source>
        <translation>偏置</translation>
    </message>
    <message>
        <source>oblique and offset</source>
        <translation>斜交且偏置</translation>
    </message>
    <message>
        <source>Kind: %1</source>
        <translation>类型：%1</translation>
    </message>
    <message>
        <source>Main pipe: radius %1 mm (%2 points, %3 mm RMS)</source>
        <translation>主管：半径 %1 mm（%2 个点，%3 mm RMS）</translation>
    </message>
    <message>
        <source>Branch pipe: radius %1 mm (%2 points, %3 mm RMS)</source>
        <translation>支管：半径 %1 mm（%2 个点，%3 mm RMS）</translation>
    </message>
    <message>
        <source>Axis angle: %1°   offset: %2 mm</source>
        <translation>轴线夹角：%1°   偏置：%2 mm</translation>
    </message>
    <message>
        <source>Seam length: %1 mm</source>
        <translation>焊缝长度：%1 mm</translation>
    </message>
    <message>
        <source>Seam to the model: %1 mm RMS (seen on %2 % of the curve)</source>
        <translation>焊缝到模型：%1 mm RMS（在曲线的 %2 % 上可见）</translation>
    </message>
    <message>
        <source>Poses: %1 (%2 key frames), largest torch step %3°</source>
        <translation>位姿：%1（%2 个关键帧），最大焊枪步进 %3°</translation>
    </message>
    <message>
        <source>Against the model (seed 001 Eqs. 15-16): position %1 mm RMS, attitude %2 rad RMS, %3 rad max</source>
        <translation>相对模型（seed 001 式 15-16）：位置 %1 mm RMS，姿态 %2 rad RMS，最大 %3 rad</translation>
    </message>
    <message>
        <source>Method: %1</source>
        <translation>方法：%1</translation>
    </message>
    <message>
        <source>Plan a steel mesh, a pipe intersection or a V-groove from the scan, or open a plan file.</source>
        <translation>根据扫描规划钢筋网、管道相贯线或 V 形坡口，或打开规划文件。</translation>
    </message>
    <message>
        <source>Groove (V-groove multi-layer)</source>
        <translation>坡口（V 形坡口多层焊）</translation>
    </message>
    <message>
        <source>Seed 003 values</source>
        <translation type="vanished">Seed 003 参数</translation>
    </message>
    <message>
        <source>Seed 003&apos;s values: its method, 13.0 mm² beads at 6.0 mm/s, 3 layers of 1, 2 and 3 beads, torch angle 10°, sections every 2 mm, openings 40-50° and depths 8-12 mm.</source>
        <translation>Seed 003 的参数：其方法，焊道 13.0 mm²、速度 6.0 mm/s，3 层分别 1、2、3 道，焊枪角 10°，每 2 mm 一个截面，开口角 40-50°，深度 8-12 mm。</translation>
    </message>
    <message>
        <source>Plan a V-groove to see its sections: the profile, the fitted lines, Pt1-Pt4 and the beads.</source>
        <translation>规划 V 形坡口后可查看其截面：轮廓、拟合直线、Pt1-Pt4 和焊道。</translation>
    </message>
    <message>
        <source>The section shown, along the seam</source>
        <translation>沿焊缝显示的截面</translation>
    </message>
    <message>
        <source>Section:</source>
        <translation>截面：</translation>
    </message>
    <message>
        <source>s (mm)</source>
        <translation>s (mm)</translation>
    </message>
    <message>
        <source>Plan a V-groove to see it along the seam.</source>
        <translation>规划 V 形坡口后可查看其沿焊缝的变化。</translation>
    </message>
    <message>
        <source>Top width (Pt1 to Pt4)</source>
        <translation>顶部宽度（Pt1 到 Pt4）</translation>
    </message>
    <message>
        <source>width (mm)</source>
        <translation>宽度 (mm)</translation>
    </message>
    <message>
        <source>Depth</source>
        <translation>深度</translation>
    </message>
    <message>
        <source>depth (mm)</source>
        <translation>深度 (mm)</translation>
    </message>
    <message>
        <source>Section area</source>
        <translation>截面面积</translation>
    </message>
    <message>
        <source>area (mm²)</source>
        <translation>面积 (mm²)</translation>
    </message>
    <message>
        <source>Planned travel speed</source>
        <translation>规划焊接速度</translation>
    </message>
    <message>
        <source>speed (mm/s)</source>
        <translation>速度 (mm/s)</translation>
    </message>
    <message>
        <source>Groove</source>
        <translation>坡口</translation>
    </message>
    <message>
        <source>Seed 003&apos;s values in the groove planner&apos;s parameters: plan to use them.</source>
        <translation type="vanished">Seed 003 的参数已填入坡口规划参数：点击规划以使用。</translation>
    </message>
    <message>
        <source>beads&apos; torch paths by layer: %1 … &amp;nbsp; %2 centreline &amp;nbsp; %3 top edges (Pt1, Pt4) &amp;nbsp; torch frames: x red, y green, z blue (towards the work); cone: the torch at each bead&apos;s start</source>
        <translation>各层焊道的焊枪路径：%1 … &amp;nbsp; %2 中心线 &amp;nbsp; %3 上边缘（Pt1、Pt4） &amp;nbsp; 焊枪坐标系：x 红、y 绿、z 蓝（指向工件）；圆锥：每道焊道起点处的焊枪</translation>
    </message>
    <message>
        <source>No groove plan: %1 (the plan shown is the previous one)</source>
        <translation>无坡口规划：%1（显示的是之前的规划）</translation>
    </message>
    <message>
        <source>No groove plan: %1</source>
        <translation>无坡口规划：%1</translation>
    </message>
    <message>
        <source>V-groove: %1 mm along the seam, %2 sections (%3 rejected), %4 beads in %5 layers, %6 poses.</source>
        <translation>V 形坡口：沿焊缝 %1 mm，%2 个截面（剔除 %3 个），%5 层共 %4 道焊道，%6 个位姿。</translation>
    </message>
    <message>
        <source>(the planned V-groove)</source>
        <translation>（规划的 V 形坡口）</translation>
    </message>
    <message>
        <source>Beads per layer (root first): %1, %2 beads in %3 layers</source>
        <translation>每层焊道数（从根部起）：%1，%3 层共 %2 道</translation>
    </message>
    <message>
        <source>Poses: %1 (%2 a bead, one a section)</source>
        <translation>位姿：%1（每道 %2 个，每个截面一个）</translation>
    </message>
    <message>
        <source>Sections: %1 over %2 mm, %3 rejected (filled from their neighbours)</source>
        <translation>截面：%2 mm 内共 %1 个，剔除 %3 个（由相邻截面补全）</translation>
    </message>
    <message>
        <source>Section area: %1-%2 mm²; travel speed %3-%4 mm/s</source>
        <translation>截面面积：%1-%2 mm²；焊接速度 %3-%4 mm/s</translation>
    </message>
    <message>
        <source>Method: %1 (%2 groove points)</source>
        <translation>方法：%1（%2 个坡口点）</translation>
    </message>
    <message>
        <source>Warnings: none</source>
        <translation>警告：无</translation>
    </message>
    <message>
        <source>Warnings: %1</source>
        <translation type="vanished">警告：%1</translation>
    </message>
    <message>
        <source>section %1 of %2, s = %3 mm, area %4 mm², %5 beads</source>
        <translation>截面 %1 / %2，s = %3 mm，面积 %4 mm²，%5 道焊道</translation>
    </message>
    <message>
        <source> (rejected: %1)</source>
        <translation>（已剔除：%1）</translation>
    </message>
    <message>
        <source>Warnings: %1 (listed under the view)</source>
        <translation>警告：%1（列于视图下方）</translation>
    </message>
    <message>
        <source>x,y,z points along the seam (CSV)</source>
        <translation>沿焊缝的 x,y,z 点（CSV）</translation>
    </message>
    <message>
        <source>The observed seam: its points in order along it, in mm in the camera frame of the scan.</source>
        <translation>观测焊缝：沿焊缝依次排列的点，单位 mm，位于扫描的相机坐标系中。</translation>
    </message>
    <message>
        <source>a JSON library or a folder of them</source>
        <translation>一个 JSON 库或包含多个库的文件夹</translation>
    </message>
    <message>
        <source>File…</source>
        <translation>文件…</translation>
    </message>
    <message>
        <source>Folder…</source>
        <translation>文件夹…</translation>
    </message>
    <message>
        <source>The CAD model seams: a JSON library file, or a folder whose JSON files are read.</source>
        <translation>CAD 模型焊缝：一个 JSON 库文件，或读取其中所有 JSON 文件的文件夹。</translation>
    </message>
    <message>
        <source>Observed seam:</source>
        <translation>观测焊缝：</translation>
    </message>
    <message>
        <source>Model library:</source>
        <translation>模型库：</translation>
    </message>
    <message>
        <source>Observed point&apos;s distance to the chosen model</source>
        <translation>观测点到所选模型的距离</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>模型</translation>
    </message>
    <message>
        <source>Score (mm²)</source>
        <translation>评分（mm²）</translation>
    </message>
    <message>
        <source>RMS (mm)</source>
        <translation>均方根（mm）</translation>
    </message>
    <message>
        <source>Inliers (%)</source>
        <translation>内点（%）</translation>
    </message>
    <message>
        <source>Coverage (%)</source>
        <translation>覆盖率（%）</translation>
    </message>
    <message>
        <source>Refined</source>
        <translation>已精化</translation>
    </message>
    <message>
        <source>Every model of the library where it fits best: the lowest score (the mean squared distance, misses counted at the inlier distance) is chosen. Refined: placed on every observed point; no: far from the best, placed on a subsample only.</source>
        <translation>库中每个模型在其最佳拟合位置：选择评分最低者（均方距离，未命中点按内点距离计）。已精化：在所有观测点上定位；否：与最佳相差甚远，仅在子样本上定位。</translation>
    </message>
    <message>
        <source>Match to CAD</source>
        <translation>匹配 CAD</translation>
    </message>
    <message>
        <source>observed points coloured by their distance to the chosen model (bar above) &amp;nbsp; %1 the chosen model moved onto them &amp;nbsp; %2 path &amp;nbsp; %3 the other models, each where it fits best &amp;nbsp; torch frames: x red, y green, z blue (towards the work); cone: the torch at the start</source>
        <translation>观测点按其到所选模型的距离着色（见上方色条） &amp;nbsp; %1 移到观测点上的所选模型 &amp;nbsp; %2 路径 &amp;nbsp; %3 其他模型，各在其最佳拟合位置 &amp;nbsp; 焊枪坐标系：x 红、y 绿、z 蓝（指向工件）；锥体：起点处的焊枪</translation>
    </message>
    <message>
        <source>Match</source>
        <translation>匹配</translation>
    </message>
    <message>
        <source>No match: %1 (the result shown is the previous one)</source>
        <translation>未匹配：%1（显示的是先前的结果）</translation>
    </message>
    <message>
        <source>No match: %1</source>
        <translation>未匹配：%1</translation>
    </message>
    <message>
        <source>Matched to %1: score %2 mm², %3 mm RMS, %4 of %5 observed points within the inlier distance; the model&apos;s path of %6 poses moved onto the part.</source>
        <translation>匹配到 %1：评分 %2 mm²，均方根 %3 mm，%5 个观测点中有 %4 个在内点距离内；模型的 %6 个位姿的路径已移到工件上。</translation>
    </message>
    <message>
        <source>(the path of %1 matched to the observed seam)</source>
        <translation>（与观测焊缝匹配的 %1 的路径）</translation>
    </message>
    <message>
        <source>Open an observed seam</source>
        <translation>打开观测焊缝</translation>
    </message>
    <message>
        <source>Points (*.csv *.txt);;All files (*)</source>
        <translation>点（*.csv *.txt）;;所有文件 (*)</translation>
    </message>
    <message>
        <source>Choose a folder of model seams</source>
        <translation>选择模型焊缝文件夹</translation>
    </message>
    <message>
        <source>Open a model library</source>
        <translation>打开模型库</translation>
    </message>
    <message>
        <source>Libraries (*.json);;All files (*)</source>
        <translation>库（*.json）;;所有文件 (*)</translation>
    </message>
    <message>
        <source>Choose the observed seam (CSV) and the model library (a JSON file or a folder).</source>
        <translation>请选择观测焊缝（CSV）和模型库（JSON 文件或文件夹）。</translation>
    </message>
    <message>
        <source>Matching…</source>
        <translation>正在匹配…</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>是</translation>
    </message>
    <message>
        <source>no (subsample)</source>
        <translation>否（子样本）</translation>
    </message>
    <message>
        <source>Model: %1</source>
        <translation>模型：%1</translation>
    </message>
    <message>
        <source>Score: %1 mm² (the mean squared distance, misses counted at the inlier distance)</source>
        <translation>评分：%1 mm²（均方距离，未命中点按内点距离计）</translation>
    </message>
    <message>
        <source>Inliers: %1 of %2 observed points (%3 %), %4 mm RMS; %5 outliers removed before matching</source>
        <translation>内点：%2 个观测点中的 %1 个（%3 %），均方根 %4 mm；匹配前去除了 %5 个离群点</translation>
    </message>
    <message>
        <source>Seen: %1 % of the model&apos;s length</source>
        <translation>已观测：模型长度的 %1 %</translation>
    </message>
    <message>
        <source>The part (observed_T_model): moved by %1 mm, turned %2° about %3</source>
        <translation>工件（observed_T_model）：平移 %1 mm，绕 %3 旋转 %2°</translation>
    </message>
    <message>
        <source>Path: %1 poses of the model&apos;s, in the observed frame</source>
        <translation>路径：模型的 %1 个位姿，位于观测坐标系中</translation>
    </message>
    <message>
        <source>Method: %1, %2 iterations, %3 ms</source>
        <translation>方法：%1，%2 次迭代，%3 ms</translation>
    </message>
    <message>
        <source>mm</source>
        <translation>mm</translation>
    </message>
    <message>
        <source>Match to CAD (observed seam to model seams)</source>
        <translation>匹配 CAD（观测焊缝对模型焊缝）</translation>
    </message>
    <message>
        <source>Li et al. 2025 values</source>
        <translation>Li 等 2025 参数</translation>
    </message>
    <message>
        <source>Li et al. 2025&apos;s values in the groove planner&apos;s parameters: plan to use them.</source>
        <translation>Li 等 2025 的参数已填入坡口规划参数：点击规划以使用。</translation>
    </message>
    <message>
        <source>The pipe-intersection planner will use the seam found in %1 (%2 points) as the observed seam: Plan runs it.</source>
        <translation>相贯线规划器将使用在 %1 中找到的焊缝（%2 个点）作为观测焊缝：点击“规划”运行。</translation>
    </message>
</context>
<context>
    <name>wb::ProductionPage</name>
    <message>
        <source>Database:</source>
        <translation>数据库：</translation>
    </message>
    <message>
        <source>an SQLite file (records.sqlite) or postgresql://user@host/db</source>
        <translation>SQLite 文件（records.sqlite）或 postgresql://user@host/db</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>浏览…</translation>
    </message>
    <message>
        <source>Open a results database</source>
        <translation>打开结果数据库</translation>
    </message>
    <message>
        <source>SQLite databases (*.sqlite *.db);;All files (*)</source>
        <translation>SQLite 数据库 (*.sqlite *.db);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>打开</translation>
    </message>
    <message>
        <source>Part type:</source>
        <translation>零件类型：</translation>
    </message>
    <message>
        <source>Quantity:</source>
        <translation>测量量：</translation>
    </message>
    <message>
        <source>Station:</source>
        <translation>工位：</translation>
    </message>
    <message>
        <source>Verdict:</source>
        <translation>判定：</translation>
    </message>
    <message>
        <source>All</source>
        <translation>全部</translation>
    </message>
    <message>
        <source>Passed</source>
        <translation>合格</translation>
    </message>
    <message>
        <source>Failed</source>
        <translation>不合格</translation>
    </message>
    <message>
        <source>Measured, not graded</source>
        <translation>已测量，未评级</translation>
    </message>
    <message>
        <source>From</source>
        <translation>从</translation>
    </message>
    <message>
        <source>to</source>
        <translation>到</translation>
    </message>
    <message>
        <source>Chart</source>
        <translation>图表</translation>
    </message>
    <message>
        <source>Specification from the standard</source>
        <translation>来自标准的规格</translation>
    </message>
    <message>
        <source>Export CSV…</source>
        <translation>导出 CSV…</translation>
    </message>
    <message>
        <source>Export the chart&apos;s points</source>
        <translation>导出图表的点</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <source>Open a results database and choose what to chart</source>
        <translation>打开结果数据库并选择要绘制的内容</translation>
    </message>
    <message>
        <source>Give a database: an SQLite file or a postgresql:// connection string.</source>
        <translation>请给出数据库：SQLite 文件或 postgresql:// 连接字符串。</translation>
    </message>
    <message>
        <source>%1: no such results database</source>
        <translation>%1：没有此结果数据库</translation>
    </message>
    <message>
        <source>%1: part types %2</source>
        <translation>%1：零件类型 %2 种</translation>
    </message>
    <message>
        <source>%1 holds no inspections yet</source>
        <translation>%1 尚无检测记录</translation>
    </message>
    <message>
        <source>All stations</source>
        <translation>全部工位</translation>
    </message>
    <message>
        <source>Open a results database and choose a part type and a quantity.</source>
        <translation>请打开结果数据库并选择零件类型和测量量。</translation>
    </message>
    <message>
        <source>A chart parameter is not valid: see the red field.</source>
        <translation>某个图表参数无效：见红色字段。</translation>
    </message>
    <message>
        <source>no recorded values of %1 for part type %2 with these filters</source>
        <translation>在这些筛选条件下，零件类型 %2 没有 %1 的记录值</translation>
    </message>
    <message>
        <source>Reading the records…</source>
        <translation>正在读取记录…</translation>
    </message>
    <message>
        <source>Charting</source>
        <translation>绘图</translation>
    </message>
    <message>
        <source>part %1, %2, %3</source>
        <translation>零件 %1，%2，%3</translation>
    </message>
    <message>
        <source>%1: subgroup means (X-bar)</source>
        <translation>%1：子组均值（X-bar）</translation>
    </message>
    <message>
        <source>%1: individuals</source>
        <translation>%1：单值</translation>
    </message>
    <message>
        <source>inspections in time order; the baseline shaded</source>
        <translation>按时间顺序的检测；基线区域带阴影</translation>
    </message>
    <message>
        <source>%1: subgroup ranges (R)</source>
        <translation>%1：子组极差（R）</translation>
    </message>
    <message>
        <source>%1: moving range</source>
        <translation>%1：移动极差</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1 points&lt;/b&gt; from %2</source>
        <translation>&lt;b&gt;%1 个点&lt;/b&gt;，来自 %2</translation>
    </message>
    <message>
        <source>Centre %1, control limits %2 … %3, sigma within %4</source>
        <translation>中心 %1，控制限 %2 … %3，组内西格玛 %4</translation>
    </message>
    <message>
        <source>Baseline: points %1 to %2</source>
        <translation>基线：第 %1 到 %2 点</translation>
    </message>
    <message>
        <source>Specification %1 … %2: Cp %3, Cpk %4, Pp %5, Ppk %6</source>
        <translation>规格 %1 … %2：Cp %3，Cpk %4，Pp %5，Ppk %6</translation>
    </message>
    <message>
        <source>No specification limit: give one, or choose a standard and its nominal.</source>
        <translation>没有规格限：请给出一个，或选择标准及其公称值。</translation>
    </message>
    <message>
        <source>No run rule is broken: the process is in control.</source>
        <translation>未违反任何判异规则：过程受控。</translation>
    </message>
    <message>
        <source>Out of control:</source>
        <translation>失控：</translation>
    </message>
    <message>
        <source>%1 (%2): first at point %3 (part %4), points flagged %5</source>
        <translation>%1（%2）：首次出现在第 %3 点（零件 %4），标记点数 %5</translation>
    </message>
    <message>
        <source>Charted %1 of %2.</source>
        <translation>已绘制 %2 的 %1。</translation>
    </message>
    <message>
        <source>Part %1 (%2) has no report file to open.</source>
        <translation>零件 %1（%2）没有可打开的报告文件。</translation>
    </message>
    <message>
        <source>Opening the report of part %1.</source>
        <translation>正在打开零件 %1 的报告。</translation>
    </message>
    <message>
        <source>Wrote %1.</source>
        <translation>已写入 %1。</translation>
    </message>
    <message>
        <source>Production records</source>
        <translation>生产记录</translation>
    </message>
</context>
<context>
    <name>wb::ResidualChart</name>
    <message>
        <source>Translation residual per pose (mm); outliers in red</source>
        <translation>各位姿的平移残差 (mm)；离群点为红色</translation>
    </message>
</context>
<context>
    <name>wb::SeamPage</name>
    <message>
        <source>Choose a frame (image, organised cloud and intrinsics), the region of interest and the parameters, then find the seam.</source>
        <translation>请选择一帧（图像、有序点云和内参）、感兴趣区域和参数，然后查找焊缝。</translation>
    </message>
    <message>
        <source>Frame and region of interest</source>
        <translation>帧与感兴趣区域</translation>
    </message>
    <message>
        <source>The camera image the edges are found in. PREFIX.pcd and PREFIX.yaml beside PREFIX.png are proposed as its frame.</source>
        <translation>用于查找边缘的相机图像。PREFIX.png 旁边的 PREFIX.pcd 和 PREFIX.yaml 会被建议作为其帧。</translation>
    </message>
    <message>
        <source>organised cloud (.pcd) or depth image</source>
        <translation>有序点云（.pcd）或深度图像</translation>
    </message>
    <message>
        <source>The frame&apos;s organised point map (the image&apos;s size) or its depth image: each chain pixel is lifted to 3-D through it.</source>
        <translation>该帧的有序点图（与图像同尺寸）或其深度图像：每个链像素都经由它提升到三维。</translation>
    </message>
    <message>
        <source>the camera&apos;s YAML</source>
        <translation>相机的 YAML 文件</translation>
    </message>
    <message>
        <source>The camera matrix that back-projects the seam points to the camera frame (mm).</source>
        <translation>将焊缝点反投影到相机坐标系（mm）的相机矩阵。</translation>
    </message>
    <message>
        <source>The rectifiable pair&apos;s left image; the right image and stereo.yaml beside it are proposed. The region of interest is in this image.</source>
        <translation>可校正图像对的左图像；会建议其旁边的右图像和 stereo.yaml。感兴趣区域位于此图像中。</translation>
    </message>
    <message>
        <source>the right camera&apos;s image</source>
        <translation>右相机的图像</translation>
    </message>
    <message>
        <source>The pair&apos;s right image, of the left image&apos;s size.</source>
        <translation>图像对的右图像，尺寸与左图像相同。</translation>
    </message>
    <message>
        <source>stereo.yaml (K1 D1 K2 D2 R T)</source>
        <translation>stereo.yaml（K1 D1 K2 D2 R T）</translation>
    </message>
    <message>
        <source>The pair&apos;s calibration as cv::stereoCalibrate writes it (T in mm).</source>
        <translation>图像对的标定，格式与 cv::stereoCalibrate 输出相同（T 以 mm 计）。</translation>
    </message>
    <message>
        <source>One frame: image and organised cloud (mono + depth)</source>
        <translation>单帧：图像和有序点云（单目 + 深度）</translation>
    </message>
    <message>
        <source>Stereo pair: left and right images</source>
        <translation>立体图像对：左图像和右图像</translation>
    </message>
    <message>
        <source>One frame: each chain pixel lifted through the organised cloud (seed 001; methods default and paper001). A stereo pair: the chains matched along the rectified rows and triangulated (seed 004; methods default and paper004).</source>
        <translation>单帧：每个链像素经有序点云提升（seed 001；方法 default 和 paper001）。立体图像对：沿校正后的行匹配链并三角化（seed 004；方法 default 和 paper004）。</translation>
    </message>
    <message>
        <source>Seam from:</source>
        <translation>焊缝来源：</translation>
    </message>
    <message>
        <source>Whole image</source>
        <translation>整幅图像</translation>
    </message>
    <message>
        <source>Rectangle drawn on the image</source>
        <translation>在图像上绘制的矩形</translation>
    </message>
    <message>
        <source>Grey-level rule (dark region, τ = 80)</source>
        <translation>灰度规则（暗区域，τ = 80）</translation>
    </message>
    <message>
        <source>Where the seam is searched: the whole image; a rectangle drawn with the mouse (Draw, then drag over the image); or seed 004&apos;s grey-level rule: the image binarised below 80, the dark region spanning the longest distance, its box and 10 px round it.</source>
        <translation>在何处查找焊缝：整幅图像；用鼠标绘制的矩形（点击“绘制”，然后在图像上拖动）；或 seed 004 的灰度规则：图像在 80 以下二值化，跨度最长的暗区域，其外接矩形及周围 10 px。</translation>
    </message>
    <message>
        <source>Draw</source>
        <translation>绘制</translation>
    </message>
    <message>
        <source>Drag over the image to draw the region of interest; the view pans again afterwards.</source>
        <translation>在图像上拖动以绘制感兴趣区域；之后视图恢复平移。</translation>
    </message>
    <message>
        <source>Region:</source>
        <translation>区域：</translation>
    </message>
    <message>
        <source>High exposure:</source>
        <translation>高曝光：</translation>
    </message>
    <message>
        <source>optional: the image at high exposure, for the grey rule</source>
        <translation>可选：高曝光图像，用于灰度规则</translation>
    </message>
    <message>
        <source>With the grey-level rule: the same view taken at high exposure, where the plates saturate and the seam stays dark; the rule is applied to it instead of the frame&apos;s image (the CLI&apos;s --roi-image).</source>
        <translation>使用灰度规则时：以高曝光拍摄的同一视图，其中板材饱和而焊缝保持黑暗；规则应用于该图像而不是帧的图像（CLI 的 --roi-image）。</translation>
    </message>
    <message>
        <source>Open the image taken at high exposure</source>
        <translation>打开高曝光图像</translation>
    </message>
    <message>
        <source>Images (*.png *.tif *.tiff *.jpg *.jpeg *.bmp);;All files (*)</source>
        <translation>图像 (*.png *.tif *.tiff *.jpg *.jpeg *.bmp);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Find the seam</source>
        <translation>查找焊缝</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Seam</source>
        <translation>焊缝</translation>
    </message>
    <message>
        <source>No seam yet.</source>
        <translation>尚无焊缝。</translation>
    </message>
    <message>
        <source>Save seam…</source>
        <translation>保存焊缝…</translation>
    </message>
    <message>
        <source>Writes the seam&apos;s points, 1 point per output spacing along the curve, as CSV x,y,z (mm, camera frame), as weldbench-cli seam -o does.</source>
        <translation>将焊缝点（沿曲线每个输出间距一个点）写为 CSV x,y,z（mm，相机坐标系），与 weldbench-cli seam -o 相同。</translation>
    </message>
    <message>
        <source>Make plan…</source>
        <translation>生成规划…</translation>
    </message>
    <message>
        <source>Opens the planning page&apos;s pipe-intersection planner on the frame&apos;s cloud with this seam as the observed seam (weldbench-cli saddle SCAN --seam SEAM.csv).</source>
        <translation>在规划页面中打开相贯线规划器，使用该帧的点云，并以此焊缝作为观测焊缝（weldbench-cli saddle SCAN --seam SEAM.csv）。</translation>
    </message>
    <message>
        <source>Choose a frame to see its image with the edges and chains found in it.</source>
        <translation>选择一帧以查看其图像及其中找到的边缘和链。</translation>
    </message>
    <message>
        <source>The fitted points&apos; distances to the B-spline appear here.</source>
        <translation>拟合点到 B 样条的距离显示在此处。</translation>
    </message>
    <message>
        <source>Finding the seam… %1</source>
        <translation>正在查找焊缝… %1</translation>
    </message>
    <message>
        <source>%1 edge pixels &amp;nbsp; chains: a colour each (the seam&apos;s after a run), %2 rejected (dashed; hover for the reason) &amp;nbsp; %3 region of interest &amp;nbsp; wheel: zoom, drag: pan, double click: fit</source>
        <translation>%1 边缘像素 &amp;nbsp; 链：每条一种颜色（运行后为焊缝链），%2 被拒绝（虚线；悬停查看原因） &amp;nbsp; %3 感兴趣区域 &amp;nbsp; 滚轮：缩放，拖动：平移，双击：适应</translation>
    </message>
    <message>
        <source>the frame&apos;s points (%1 in the region of interest); %2 lifted seam points; %3 the B-spline (camera frame, mm)</source>
        <translation>该帧的点（%1 在感兴趣区域内）；%2 提升的焊缝点；%3 B 样条（相机坐标系，mm）</translation>
    </message>
    <message>
        <source>Fitted points&apos; distance to the B-spline</source>
        <translation>拟合点到 B 样条的距离</translation>
    </message>
    <message>
        <source>along the seam (mm)</source>
        <translation>沿焊缝（mm）</translation>
    </message>
    <message>
        <source>residual (mm)</source>
        <translation>残差（mm）</translation>
    </message>
    <message>
        <source>Draw a rectangle on the image (Draw, then drag).</source>
        <translation>在图像上绘制一个矩形（点击“绘制”，然后拖动）。</translation>
    </message>
    <message>
        <source>No dark region: %1</source>
        <translation>无暗区域：%1</translation>
    </message>
    <message>
        <source>The whole image.</source>
        <translation>整幅图像。</translation>
    </message>
    <message>
        <source>x %1, y %2, %3 × %4 px</source>
        <translation>x %1，y %2，%3 × %4 px</translation>
    </message>
    <message>
        <source>Draw the region of interest on the image first (Draw, then drag), or choose the whole image.</source>
        <translation>请先在图像上绘制感兴趣区域（点击“绘制”，然后拖动），或选择整幅图像。</translation>
    </message>
    <message>
        <source>The region of interest x %1, y %2, %3 × %4 px is not inside the %5 × %6 image; nothing was changed.</source>
        <translation>感兴趣区域 x %1，y %2，%3 × %4 px 不在 %5 × %6 的图像内；未做任何更改。</translation>
    </message>
    <message>
        <source>chain %1: %2 px, not yet tested against the depth map (Find the seam)</source>
        <translation>链 %1：%2 px，尚未对照深度图检验（查找焊缝）</translation>
    </message>
    <message>
        <source>is %1 but %2 is %3</source>
        <translation>尺寸为 %1，但 %2 的尺寸为 %3</translation>
    </message>
    <message>
        <source>Edges</source>
        <translation>边缘</translation>
    </message>
    <message>
        <source>No dark region for the grey-level rule: %1</source>
        <translation>灰度规则未找到暗区域：%1</translation>
    </message>
    <message>
        <source>Preview: %1 edge pixels, %2 chains of at least the shortest chain&apos;s length; edges %3 ms, chains %4 ms</source>
        <translation>预览：%1 个边缘像素，%2 条不短于最短链长度的链；边缘 %3 ms，链 %4 ms</translation>
    </message>
    <message>
        <source>The seam needs the frame&apos;s image, its organised cloud (or depth image) and its intrinsics.</source>
        <translation>查找焊缝需要该帧的图像、其有序点云（或深度图像）及其内参。</translation>
    </message>
    <message>
        <source>deepest pixel of the depth profile (paper001)</source>
        <translation>深度剖面的最深像素（paper001）</translation>
    </message>
    <message>
        <source>two lines fitted to the depth profile (default)</source>
        <translation>对深度剖面拟合的两条直线（default）</translation>
    </message>
    <message>
        <source>reading the frame</source>
        <translation>读取帧</translation>
    </message>
    <message>
        <source>the seam</source>
        <translation>焊缝</translation>
    </message>
    <message>
        <source>the 3-D view</source>
        <translation>三维视图</translation>
    </message>
    <message>
        <source>the region of interest x %1, y %2, %3 × %4 px is not inside the %5 × %6 image</source>
        <translation>感兴趣区域 x %1，y %2，%3 × %4 px 不在 %5 × %6 的图像内</translation>
    </message>
    <message>
        <source>Finding the seam…</source>
        <translation>正在查找焊缝…</translation>
    </message>
    <message>
        <source>The stereo seam needs the left image, the right image and the pair&apos;s calibration.</source>
        <translation>立体焊缝需要左图像、右图像和图像对的标定。</translation>
    </message>
    <message>
        <source>seed 004&apos;s matching rules, the edge pixel triangulated (paper004)</source>
        <translation>seed 004 的匹配规则，三角化边缘像素（paper004）</translation>
    </message>
    <message>
        <source>matches along the chain&apos;s median disparity, the dark line&apos;s centre triangulated (default)</source>
        <translation>沿链的视差中值筛选匹配，三角化暗线中心（default）</translation>
    </message>
    <message>
        <source>reading the pair</source>
        <translation>读取图像对</translation>
    </message>
    <message>
        <source>Cancelled; the shown seam is unchanged.</source>
        <translation>已取消；显示的焊缝保持不变。</translation>
    </message>
    <message>
        <source>%1 (the shown seam is unchanged)</source>
        <translation>%1（显示的焊缝保持不变）</translation>
    </message>
    <message>
        <source>rejected: only %1 of its %2 pixels (%3 %) lie on a groove of the depth map; a seam chain needs %4 %</source>
        <translation>已拒绝：其 %2 个像素中只有 %1 个（%3 %）位于深度图的凹槽上；焊缝链需要 %4 %</translation>
    </message>
    <message>
        <source>seam chain %1: %2 px beside the dark line, matched in the right image</source>
        <translation>焊缝链 %1：暗线旁的 %2 px，已在右图像中匹配</translation>
    </message>
    <message>
        <source>seam chain %1: %2 px, lifted to 3-D</source>
        <translation>焊缝链 %1：%2 px，已提升到三维</translation>
    </message>
    <message>
        <source>Found the seam in %1.</source>
        <translation>已在 %1 中找到焊缝。</translation>
    </message>
    <message>
        <source>Method: %1</source>
        <translation>方法：%1</translation>
    </message>
    <message>
        <source>Region: the whole image</source>
        <translation>区域：整幅图像</translation>
    </message>
    <message>
        <source>Region: x %1, y %2, %3 × %4 px</source>
        <translation>区域：x %1，y %2，%3 × %4 px</translation>
    </message>
    <message>
        <source>Seam chains: %1 of %2 chains in the region (%3 rejected)</source>
        <translation>焊缝链：区域内 %2 条链中的 %1 条（%3 条被拒绝）</translation>
    </message>
    <message>
        <source>Matches: %1 of %2 chain pixels (disparities %3-%4 px); %5 triangulated, %6 dropped by the filters; %7 fitted</source>
        <translation>匹配：%2 个链像素中的 %1 个（视差 %3-%4 px）；%5 个已三角化，%6 个被滤除；%7 个参与拟合</translation>
    </message>
    <message>
        <source>Lifted points: %1 (%2 interpolated along a chain), %3 dropped by the filters; %4 fitted</source>
        <translation>提升的点：%1（其中 %2 沿链插值），%3 被滤除；%4 参与拟合</translation>
    </message>
    <message>
        <source>Fit RMS: %1 mm, largest %2 mm (%3 control points, degree %4)</source>
        <translation>拟合 RMS：%1 mm，最大 %2 mm（%3 个控制点，%4 次）</translation>
    </message>
    <message>
        <source>Length: %1 mm, %2 output points</source>
        <translation>长度：%1 mm，%2 个输出点</translation>
    </message>
    <message>
        <source>Time: %1 ms (%2)</source>
        <translation>时间：%1 ms（%2）</translation>
    </message>
    <message>
        <source>Save the seam</source>
        <translation>保存焊缝</translation>
    </message>
    <message>
        <source>Seam points (*.csv);;All files (*)</source>
        <translation>焊缝点 (*.csv);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Saved %1 seam points to %2.</source>
        <translation>已将 %1 个焊缝点保存到 %2。</translation>
    </message>
</context>
<context>
    <name>wb::SegmentPage</name>
    <message>
        <source>Choose an image (with its frame&apos;s cloud and intrinsics for the 3-D seam) and run the network.</source>
        <translation>请选择一幅图像（如需三维焊缝，还需该帧的点云和内参），然后运行网络。</translation>
    </message>
    <message>
        <source>Image and network</source>
        <translation>图像与网络</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation type="vanished">浏览…</translation>
    </message>
    <message>
        <source>Images (*.png *.tif *.tiff *.jpg *.jpeg *.bmp);;All files (*)</source>
        <translation type="vanished">图像 (*.png *.tif *.tiff *.jpg *.jpeg *.bmp);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Image:</source>
        <translation type="vanished">图像：</translation>
    </message>
    <message>
        <source>grey or colour image, 8- or 16-bit</source>
        <translation type="vanished">灰度或彩色图像，8 位或 16 位</translation>
    </message>
    <message>
        <source>The camera image the network looks at. PREFIX.pcd and PREFIX.yaml beside PREFIX.png are proposed as its frame.</source>
        <translation>网络所处理的相机图像。PREFIX.png 旁边的 PREFIX.pcd 和 PREFIX.yaml 会被建议作为其帧。</translation>
    </message>
    <message>
        <source>Open an image</source>
        <translation type="vanished">打开图像</translation>
    </message>
    <message>
        <source>Cloud or depth:</source>
        <translation type="vanished">点云或深度：</translation>
    </message>
    <message>
        <source>optional: organised cloud (.pcd) or depth image</source>
        <translation>可选：有序点云（.pcd）或深度图像</translation>
    </message>
    <message>
        <source>The frame&apos;s organised point map (the image&apos;s size) or its depth image: the seam&apos;s samples take their depth from it.</source>
        <translation>该帧的有序点图（与图像同尺寸）或其深度图像：焊缝采样点从中获取深度。</translation>
    </message>
    <message>
        <source>Open the frame&apos;s cloud or depth image</source>
        <translation type="vanished">打开该帧的点云或深度图像</translation>
    </message>
    <message>
        <source>Organised clouds and depth images (*.pcd *.png *.tif *.tiff);;All files (*)</source>
        <translation type="vanished">有序点云和深度图像 (*.pcd *.png *.tif *.tiff);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Intrinsics:</source>
        <translation type="vanished">内参：</translation>
    </message>
    <message>
        <source>optional: the camera&apos;s YAML</source>
        <translation>可选：相机的 YAML 文件</translation>
    </message>
    <message>
        <source>The camera matrix that back-projects the samples to the camera frame (mm).</source>
        <translation>将采样点反投影到相机坐标系（mm）的相机矩阵。</translation>
    </message>
    <message>
        <source>Open the camera intrinsics</source>
        <translation type="vanished">打开相机内参</translation>
    </message>
    <message>
        <source>Intrinsics (*.yaml *.yml *.xml *.json);;All files (*)</source>
        <translation type="vanished">内参 (*.yaml *.yml *.xml *.json);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Network:</source>
        <translation>网络：</translation>
    </message>
    <message>
        <source>the shipped network</source>
        <translation>随附的网络</translation>
    </message>
    <message>
        <source>An ONNX network of the same form as the shipped one; empty: the shipped network.</source>
        <translation>与随附网络形式相同的 ONNX 网络；留空：使用随附的网络。</translation>
    </message>
    <message>
        <source>Open an ONNX network</source>
        <translation>打开 ONNX 网络</translation>
    </message>
    <message>
        <source>ONNX networks (*.onnx);;All files (*)</source>
        <translation>ONNX 网络 (*.onnx);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Find the weld</source>
        <translation>查找焊缝</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>结果</translation>
    </message>
    <message>
        <source>No result yet.</source>
        <translation>尚无结果。</translation>
    </message>
    <message>
        <source>Run the network to see the image with the weld it finds.</source>
        <translation>运行网络以查看图像及其找到的焊缝。</translation>
    </message>
    <message>
        <source>%1 weld mask &amp;nbsp; %2 skeleton samples &amp;nbsp; %3 region of interest (dashed) &amp;nbsp; wheel: zoom, drag: pan, double click: fit</source>
        <translation>%1 焊缝掩膜 &amp;nbsp; %2 骨架采样点 &amp;nbsp; %3 感兴趣区域（虚线） &amp;nbsp; 滚轮：缩放，拖动：平移，双击：适应窗口</translation>
    </message>
    <message>
        <source>the frame&apos;s points: %1 in the mask, %2 in the region of interest; %3 the seam&apos;s 3-D samples (camera frame, mm)</source>
        <translation>该帧的点：%1 在掩膜内，%2 在感兴趣区域内；%3 焊缝的三维采样点（相机坐标系，mm）</translation>
    </message>
    <message>
        <source>Finding the weld… %1</source>
        <translation>正在查找焊缝… %1</translation>
    </message>
    <message>
        <source>The cloud (or depth image) and the intrinsics go together: give both or neither.</source>
        <translation>点云（或深度图像）和内参须同时给出：要么都给，要么都不给。</translation>
    </message>
    <message>
        <source>reading the image</source>
        <translation>读取图像</translation>
    </message>
    <message>
        <source>the network</source>
        <translation>网络</translation>
    </message>
    <message>
        <source>the skeleton</source>
        <translation>骨架</translation>
    </message>
    <message>
        <source>the 3-D points</source>
        <translation>三维点</translation>
    </message>
    <message>
        <source>%1: the network found no weld (no pixel reaches the mask probability)</source>
        <translation>%1：网络未找到焊缝（没有像素达到掩膜概率）</translation>
    </message>
    <message>
        <source>Finding the weld…</source>
        <translation>正在查找焊缝…</translation>
    </message>
    <message>
        <source>Cancelled; the shown result is unchanged.</source>
        <translation>已取消；显示的结果保持不变。</translation>
    </message>
    <message>
        <source>Confidence: %1 (mean weld probability over the mask)</source>
        <translation>置信度：%1（掩膜上的平均焊缝概率）</translation>
    </message>
    <message>
        <source>Mask: %1 pixels (%2 % of the image)</source>
        <translation>掩膜：%1 像素（占图像的 %2 %）</translation>
    </message>
    <message>
        <source>ROI: x %1, y %2, %3 × %4 px</source>
        <translation>ROI：x %1，y %2，%3 × %4 px</translation>
    </message>
    <message>
        <source>Network input: %1 × %2 px (image %3 × %4)</source>
        <translation>网络输入：%1 × %2 px（图像 %3 × %4）</translation>
    </message>
    <message>
        <source>Skeleton: %1 samples along %2 px of path (%3 skeleton pixels)</source>
        <translation>骨架：沿 %2 px 路径的 %1 个采样点（%3 个骨架像素）</translation>
    </message>
    <message>
        <source>Skeleton: none</source>
        <translation>骨架：无</translation>
    </message>
    <message>
        <source>3-D seam: %1 points with a depth, %2 samples without; %3 frame points in the ROI</source>
        <translation>三维焊缝：%1 个点有深度，%2 个采样点无深度；ROI 内有 %3 个帧点</translation>
    </message>
    <message>
        <source>Time: %1 ms (%2)</source>
        <translation>时间：%1 ms（%2）</translation>
    </message>
    <message>
        <source>Network: %1</source>
        <translation>网络：%1</translation>
    </message>
    <message>
        <source>Found the weld in %1.</source>
        <translation>已在 %1 中找到焊缝。</translation>
    </message>
    <message>
        <source>No skeleton: %1</source>
        <translation>无骨架：%1</translation>
    </message>
    <message>
        <source>Show in the main window</source>
        <translation>在主窗口中显示</translation>
    </message>
    <message>
        <source>Opens the frame&apos;s cloud in the main window (unless it is shown there) and draws the seam&apos;s 3-D samples over it.</source>
        <translation>在主窗口中打开该帧的点云（若尚未显示），并在其上绘制焊缝的三维采样点。</translation>
    </message>
</context>
<context>
    <name>wb::SessionManager</name>
    <message>
        <source>The autosaved session was discarded.</source>
        <translation>已丢弃自动保存的会话。</translation>
    </message>
    <message>
        <source>Open re&amp;cipe…</source>
        <translation>打开配方(&amp;C)…</translation>
    </message>
    <message>
        <source>Runs a recipe file on the shown layer, one new layer per stage</source>
        <translation>在显示的图层上运行配方文件，每个步骤生成一个新图层</translation>
    </message>
    <message>
        <source>Open sess&amp;ion…</source>
        <translation>打开会话(&amp;I)…</translation>
    </message>
    <message>
        <source>Save session…</source>
        <translation>保存会话…</translation>
    </message>
    <message>
        <source>&amp;Presets</source>
        <translation>预设(&amp;P)</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Recover</source>
        <translation>恢复</translation>
    </message>
    <message>
        <source>Discard</source>
        <translation>丢弃</translation>
    </message>
    <message>
        <source>Running %1…</source>
        <translation>正在运行 %1…</translation>
    </message>
    <message>
        <source>%1 cancelled; nothing changed.</source>
        <translation>%1 已取消；未做任何更改。</translation>
    </message>
    <message>
        <source>Open recipe</source>
        <translation>打开配方</translation>
    </message>
    <message>
        <source>Recipes (*.json);;All files (*)</source>
        <translation>配方 (*.json);;所有文件 (*)</translation>
    </message>
    <message>
        <source>%1: wait for %2 to finish (or cancel it).</source>
        <translation>%1：请等待 %2 完成（或将其取消）。</translation>
    </message>
    <message>
        <source>%1: the recipe has no stages; nothing to run.</source>
        <translation>%1：配方中没有步骤；无可运行内容。</translation>
    </message>
    <message>
        <source>%1: no layer is shown to run the recipe on; open a scan first.</source>
        <translation>%1：没有显示可运行配方的图层；请先打开扫描。</translation>
    </message>
    <message>
        <source>Ran %1: %2 stages, %3 points left</source>
        <translation>已运行 %1：%2 个步骤，剩余 %3 个点</translation>
    </message>
    <message>
        <source>%1: no scan is open; there is no session to save.</source>
        <translation>%1：未打开扫描；没有可保存的会话。</translation>
    </message>
    <message>
        <source>Saved the session to %1</source>
        <translation>已将会话保存到 %1</translation>
    </message>
    <message>
        <source>Save session</source>
        <translation>保存会话</translation>
    </message>
    <message>
        <source>WeldBench sessions (*.wbsession.json *.json);;All files (*)</source>
        <translation>WeldBench 会话 (*.wbsession.json *.json);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Open session</source>
        <translation>打开会话</translation>
    </message>
    <message>
        <source>%1 The current session stays.</source>
        <translation>%1 当前会话保持不变。</translation>
    </message>
    <message>
        <source>Opened the session %1: %2 layers</source>
        <translation>已打开会话 %1：%2 个图层</translation>
    </message>
    <message>
        <source>Another WeldBench is running; this window does not autosave.</source>
        <translation>另一个 WeldBench 正在运行；此窗口不自动保存。</translation>
    </message>
    <message>
        <source>%1 with %2 layers, saved %3</source>
        <translation>%1，含 %2 个图层，保存于 %3</translation>
    </message>
    <message>
        <source>WeldBench did not exit cleanly last time. Recover the autosaved session (%1)?</source>
        <translation>WeldBench 上次未正常退出。是否恢复自动保存的会话（%1）？</translation>
    </message>
    <message>
        <source>Autosave failed: %1</source>
        <translation>自动保存失败：%1</translation>
    </message>
</context>
<context>
    <name>wb::StagePanel</name>
    <message>
        <source>Choose from the list</source>
        <translation>从列表中选择</translation>
    </message>
    <message>
        <source>%1 = %2 is not a %3</source>
        <translation>%1 = %2 不是 %3</translation>
    </message>
    <message>
        <source>Not applied, kept the previous value: %1</source>
        <translation>未应用，保留先前的值：%1</translation>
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
        <translation>x、y、z：平移；W、P、R：绕固定 X、Y、Z 轴的角度（度），R = Rz(R)·Ry(P)·Rx(W)。</translation>
    </message>
</context>
<context>
    <name>wb::StagePresetBar</name>
    <message>
        <source>Type a name for the preset (without / or \) in the preset box, then Save.</source>
        <translation>在预设框中输入预设名称（不含 / 或 \），然后点击“保存”。</translation>
    </message>
    <message>
        <source>The values are not valid; the preset &quot;%1&quot; was not saved.</source>
        <translation>参数值无效；未保存预设“%1”。</translation>
    </message>
    <message>
        <source>Saved the preset &quot;%1&quot;.</source>
        <translation>已保存预设“%1”。</translation>
    </message>
    <message>
        <source>it is missing or not a JSON object</source>
        <translation>缺失或不是 JSON 对象</translation>
    </message>
    <message>
        <source>preset &quot;%1&quot;</source>
        <translation>预设“%1”</translation>
    </message>
    <message>
        <source>The preset &quot;%1&quot; cannot be used: %2</source>
        <translation>无法使用预设“%1”：%2</translation>
    </message>
    <message>
        <source>Preset &quot;%1&quot;</source>
        <translation>预设“%1”</translation>
    </message>
    <message>
        <source>Deleted the preset &quot;%1&quot;.</source>
        <translation>已删除预设“%1”。</translation>
    </message>
    <message>
        <source>Preset:</source>
        <translation>预设：</translation>
    </message>
    <message>
        <source>name</source>
        <translation>名称</translation>
    </message>
    <message>
        <source>Pick a saved preset, or type a name and press Save to keep the current values.</source>
        <translation>选择已保存的预设，或输入名称并点击“保存”以保留当前值。</translation>
    </message>
    <message>
        <source>Save</source>
        <translation>保存</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>删除</translation>
    </message>
    <message>
        <source>Deletes the preset named in the box.</source>
        <translation>删除框中指定的预设。</translation>
    </message>
</context>
<context>
    <name>wb::TJointDrawing</name>
    <message>
        <source>nominal leg</source>
        <translation>名义焊脚</translation>
    </message>
    <message>
        <source>leg min (AWS)</source>
        <translation>焊脚最小值 (AWS)</translation>
    </message>
    <message>
        <source>Enter the nominal leg to see the AWS D1.1 undersize limit.</source>
        <translation>输入名义焊脚以查看 AWS D1.1 尺寸不足限值。</translation>
    </message>
    <message>
        <source>nominal a</source>
        <translation>名义 a</translation>
    </message>
    <message>
        <source>a max (%1)</source>
        <translation>a 最大值 (%1)</translation>
    </message>
    <message>
        <source>a min (%1)</source>
        <translation>a 最小值 (%1)</translation>
    </message>
    <message>
        <source>Enter the nominal throat to see the ISO 5817 throat limits.</source>
        <translation>输入名义焊喉厚度以查看 ISO 5817 焊喉限值。</translation>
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
        <translation>焊趾（底板）</translation>
    </message>
    <message>
        <source>toe (rib)</source>
        <translation>焊趾（肋板）</translation>
    </message>
    <message>
        <source>Not measured here: %1</source>
        <translation>此处未测量：%1</translation>
    </message>
    <message>
        <source>root</source>
        <translation>根部</translation>
    </message>
    <message>
        <source>Cross-section at s = %1 mm</source>
        <translation>s = %1 mm 处的截面</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>leg height h</source>
        <translation>焊脚高度 h</translation>
    </message>
    <message>
        <source>leg width b</source>
        <translation>焊脚宽度 b</translation>
    </message>
    <message>
        <source>throat a</source>
        <translation>焊喉厚度 a</translation>
    </message>
    <message>
        <source>no measured slices</source>
        <translation>没有已测量的切片</translation>
    </message>
    <message>
        <source>s along the weld (mm)</source>
        <translation>沿焊缝的 s (mm)</translation>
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
        <translation>第 %1 页</translation>
    </message>
    <message>
        <source>T-joint weld report - %1</source>
        <translation>T 形接头焊缝报告 - %1</translation>
    </message>
    <message>
        <source>T-joint fillet weld inspection</source>
        <translation>T 形接头角焊缝检测</translation>
    </message>
    <message>
        <source>Scan: %1    Date: %2    Points: %3    Method: %4</source>
        <translation>扫描：%1    日期：%2    点数：%3    方法：%4</translation>
    </message>
    <message>
        <source>seed 002 pipeline (for comparison)</source>
        <translation type="vanished">seed 002 流程（用于对比）</translation>
    </message>
    <message>
        <source>default (WeldBench)</source>
        <translation>默认 (WeldBench)</translation>
    </message>
    <message>
        <source>Weld length: %1 mm in %2 slices    Nominal throat a: %3    Nominal leg: %4</source>
        <translation>焊缝长度：%1 mm，共 %2 个切片    名义焊喉厚度 a：%3    名义焊脚：%4</translation>
    </message>
    <message>
        <source>not given</source>
        <translation>未给定</translation>
    </message>
    <message>
        <source>ISO 5817 level %1 required:</source>
        <translation>要求 ISO 5817 质量等级 %1：</translation>
    </message>
    <message>
        <source>Welding angle %1 ± %2 deg (from the two plate planes).</source>
        <translation>焊接角度 %1 ± %2 deg（由两个板平面求得）。</translation>
    </message>
    <message>
        <source>Warning: %1</source>
        <translation>警告：%1</translation>
    </message>
    <message>
        <source>Measurements along the weld</source>
        <translation>沿焊缝的测量值</translation>
    </message>
    <message>
        <source>leg height h, root to toe on the rib (mm)</source>
        <translation>焊脚高度 h，根部到肋板上的焊趾 (mm)</translation>
    </message>
    <message>
        <source>leg width b, root to toe on the base (mm)</source>
        <translation>焊脚宽度 b，根部到底板上的焊趾 (mm)</translation>
    </message>
    <message>
        <source>throat a (mm)</source>
        <translation>焊喉厚度 a (mm)</translation>
    </message>
    <message>
        <source>convexity (mm, negative = concave)</source>
        <translation>凸度（mm，负值为内凹）</translation>
    </message>
    <message>
        <source>face width, toe to toe (mm)</source>
        <translation>焊缝宽度，焊趾到焊趾 (mm)</translation>
    </message>
    <message>
        <source>asymmetry |h - b| (mm)</source>
        <translation>不对称度 |h - b| (mm)</translation>
    </message>
    <message>
        <source>toe angle on the base (deg)</source>
        <translation>底板上的焊趾角 (deg)</translation>
    </message>
    <message>
        <source>toe angle on the rib (deg)</source>
        <translation>肋板上的焊趾角 (deg)</translation>
    </message>
    <message>
        <source>cross-section area (mm²)</source>
        <translation>截面面积 (mm²)</translation>
    </message>
    <message>
        <source>quantity</source>
        <translation>量</translation>
    </message>
    <message>
        <source>mean</source>
        <translation>平均值</translation>
    </message>
    <message>
        <source>min</source>
        <translation>最小值</translation>
    </message>
    <message>
        <source>max</source>
        <translation>最大值</translation>
    </message>
    <message>
        <source>std</source>
        <translation>标准差</translation>
    </message>
    <message>
        <source>std. error</source>
        <translation>标准误差</translation>
    </message>
    <message>
        <source>slices</source>
        <translation>切片数</translation>
    </message>
    <message>
        <source>not measured</source>
        <translation>未测量</translation>
    </message>
    <message>
        <source>Plate noise %1 mm (RMS about the fitted planes), point spacing about %2 mm.</source>
        <translation>板噪声 %1 mm（相对拟合平面的 RMS），点间距约 %2 mm。</translation>
    </message>
    <message>
        <source>Leg height h, leg width b and throat a along the weld</source>
        <translation>沿焊缝的焊脚高度 h、焊脚宽度 b 和焊喉厚度 a</translation>
    </message>
    <message>
        <source>ISO 5817 quality levels</source>
        <translation>ISO 5817 质量等级</translation>
    </message>
    <message>
        <source>AWS D1.1 fillet weld profile</source>
        <translation>AWS D1.1 角焊缝轮廓</translation>
    </message>
    <message>
        <source>One cross-section (the middle of the weld)</source>
        <translation>一个截面（焊缝中部）</translation>
    </message>
    <message>
        <source>leg height h: %1 mm</source>
        <translation>焊脚高度 h：%1 mm</translation>
    </message>
    <message>
        <source>leg width b: %1 mm</source>
        <translation>焊脚宽度 b：%1 mm</translation>
    </message>
    <message>
        <source>throat a: %1 mm</source>
        <translation>焊喉厚度 a：%1 mm</translation>
    </message>
    <message>
        <source>convexity: %1 mm</source>
        <translation>凸度：%1 mm</translation>
    </message>
    <message>
        <source>convexity: not measured</source>
        <translation>凸度：未测量</translation>
    </message>
    <message>
        <source>toe angles, base / rib: %1 / %2 deg</source>
        <translation>焊趾角，底板 / 肋板：%1 / %2 deg</translation>
    </message>
    <message>
        <source>area: %1 mm²</source>
        <translation>面积：%1 mm²</translation>
    </message>
    <message>
        <source>points in the slice: %1</source>
        <translation>切片中的点数：%1</translation>
    </message>
    <message>
        <source>Blue: the scan&apos;s points in the slice; orange: the fitted face; dashed: the line through the toes; green: the throat; red: the legs from the root line; purple: the convexity.</source>
        <translation>蓝色：切片中的扫描点；橙色：拟合的焊缝表面；虚线：经过焊趾的直线；绿色：焊喉厚度；红色：从根部线起的焊脚；紫色：凸度。</translation>
    </message>
    <message>
        <source>Slices (ISO 5817 verdict at level %1)</source>
        <translation>切片（按质量等级 %1 的 ISO 5817 判定）</translation>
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
        <translation>凸度</translation>
    </message>
    <message>
        <source>min toe angle</source>
        <translation>最小焊趾角</translation>
    </message>
    <message>
        <source>verdict</source>
        <translation>判定</translation>
    </message>
    <message>
        <source>Method and limits</source>
        <translation>方法与限值</translation>
    </message>
    <message>
        <source>Limits: %1 (%2) and %3 (%4). The tables are data files; check them against the editions on the drawing. Generated by %5 on %6.</source>
        <translation>限值：%1 (%2) 和 %3 (%4)。这些表格是数据文件；请对照图纸上的标准版本进行核对。由 %5 于 %6 生成。</translation>
    </message>
    <message>
        <source>region growing and FPFH (for comparison)</source>
        <translation>区域生长与 FPFH（用于对比）</translation>
    </message>
</context>
<context>
    <name>wb::UcsPage</name>
    <message>
        <source>  (rotation | translation, mm)</source>
        <translation>  （旋转 | 平移，mm）</translation>
    </message>
    <message>
        <source>Inputs</source>
        <translation>输入</translation>
    </message>
    <message>
        <source>the scan loaded in the main window, or a scan file</source>
        <translation>主窗口中加载的扫描，或一个扫描文件</translation>
    </message>
    <message>
        <source>Open scan…</source>
        <translation>打开扫描…</translation>
    </message>
    <message>
        <source>Scan</source>
        <translation>扫描</translation>
    </message>
    <message>
        <source>(no scan)</source>
        <translation>（无扫描）</translation>
    </message>
    <message>
        <source>CSV x,y,z[,name] in the robot base, rows PA, PB, PC, …; empty: camera only</source>
        <translation>机器人基坐标系中的 CSV x,y,z[,名称]，各行依次为 PA、PB、PC、…；留空：仅相机</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>浏览…</translation>
    </message>
    <message>
        <source>Taught points</source>
        <translation>示教点</translation>
    </message>
    <message>
        <source>as many as found</source>
        <translation>找到多少算多少</translation>
    </message>
    <message>
        <source>Fix the machined half-angle at</source>
        <translation>将加工半角固定为</translation>
    </message>
    <message>
        <source>Vendor (KUKA, Fanuc, Yaskawa)</source>
        <translation type="vanished">厂商（KUKA、Fanuc、Yaskawa）</translation>
    </message>
    <message>
        <source>Paper (seed 003)</source>
        <translation type="vanished">论文 (seed 003)</translation>
    </message>
    <message>
        <source>Points after PC are checkpoints (not in the fit)</source>
        <translation>PC 之后的点为检查点（不参与拟合）</translation>
    </message>
    <message>
        <source>Checkpoints</source>
        <translation>检查点</translation>
    </message>
    <message>
        <source>Calibrate</source>
        <translation>标定</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Save result…</source>
        <translation>保存结果…</translation>
    </message>
    <message>
        <source>camera_T_ucs, base_T_ucs and base_T_camera after a calibration</source>
        <translation>标定后的 camera_T_ucs、base_T_ucs 和 base_T_camera</translation>
    </message>
    <message>
        <source>Block</source>
        <translation>块</translation>
    </message>
    <message>
        <source>Apex x (mm)</source>
        <translation>锥顶 x (mm)</translation>
    </message>
    <message>
        <source>Apex y (mm)</source>
        <translation>锥顶 y (mm)</translation>
    </message>
    <message>
        <source>Apex z (mm)</source>
        <translation>锥顶 z (mm)</translation>
    </message>
    <message>
        <source>Axis</source>
        <translation>轴线</translation>
    </message>
    <message>
        <source>Half-angle (°)</source>
        <translation>半角 (°)</translation>
    </message>
    <message>
        <source>RMS (mm)</source>
        <translation>RMS (mm)</translation>
    </message>
    <message>
        <source>Points</source>
        <translation>点数</translation>
    </message>
    <message>
        <source>Apex σ x, y, z (mm)</source>
        <translation>锥顶 σ x, y, z (mm)</translation>
    </message>
    <message>
        <source>Point</source>
        <translation>点</translation>
    </message>
    <message>
        <source>Role</source>
        <translation>角色</translation>
    </message>
    <message>
        <source>Camera X</source>
        <translation>相机 X</translation>
    </message>
    <message>
        <source>Camera Y</source>
        <translation>相机 Y</translation>
    </message>
    <message>
        <source>Camera Z</source>
        <translation>相机 Z</translation>
    </message>
    <message>
        <source>Robot X</source>
        <translation>机器人 X</translation>
    </message>
    <message>
        <source>Robot Y</source>
        <translation>机器人 Y</translation>
    </message>
    <message>
        <source>Robot Z</source>
        <translation>机器人 Z</translation>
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
        <translation>用户坐标系中的位置 (mm)：经 base_T_camera 变换的拟合锥顶（相机）和示教点（机器人）；Δ = 相机 − 机器人。</translation>
    </message>
    <message>
        <source>&lt;b&gt;Fitted cones&lt;/b&gt; (scan frame)</source>
        <translation>&lt;b&gt;拟合的锥&lt;/b&gt;（扫描坐标系）</translation>
    </message>
    <message>
        <source>&lt;b&gt;Residuals and checkpoints&lt;/b&gt; (user frame, camera − robot, as seed 003 table 2)</source>
        <translation type="vanished">&lt;b&gt;残差和检查点&lt;/b&gt;（用户坐标系，相机 − 机器人，同 seed 003 表 2）</translation>
    </message>
    <message>
        <source>Z = (PC−PA) × (PB−PA), as seed 003 writes it: the vendor frame turned 180° about X (Z and Y flipped).</source>
        <translation type="vanished">Z = (PC−PA) × (PB−PA)，按 seed 003 的写法：厂商坐标系绕 X 旋转 180°（Z 和 Y 反向）。</translation>
    </message>
    <message>
        <source>Origin PA, X towards PB, Z = (PB−PA) × (PC−PA), Y = Z × X: the robot&apos;s three-point user frame.</source>
        <translation type="vanished">原点 PA，X 指向 PB，Z = (PB−PA) × (PC−PA)，Y = Z × X：机器人的三点用户坐标系。</translation>
    </message>
    <message>
        <source>%1: %2 points, %3 × %4 × %5 mm</source>
        <translation>%1：%2 个点，%3 × %4 × %5 mm</translation>
    </message>
    <message>
        <source>Under 5 mm across: probably in metres. Scale it to millimetres in the main window (or convert the file) before calibrating.</source>
        <translation>跨度不足 5 mm：可能以米为单位。标定前请在主窗口中将其换算为毫米（或转换文件）。</translation>
    </message>
    <message>
        <source>Reading %1…</source>
        <translation>正在读取 %1…</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>已取消。</translation>
    </message>
    <message>
        <source>Scan not read: %1</source>
        <translation>未读取扫描：%1</translation>
    </message>
    <message>
        <source>Scan read. Choose the taught points (or none for the camera side only) and calibrate.</source>
        <translation>已读取扫描。请选择示教点（或不选，仅标定相机侧），然后进行标定。</translation>
    </message>
    <message>
        <source>(no taught points: the user frame in the camera only)</source>
        <translation>（无示教点：仅相机中的用户坐标系）</translation>
    </message>
    <message>
        <source>%1 (%2) mm, line %3</source>
        <translation>%1 (%2) mm，第 %3 行</translation>
    </message>
    <message>
        <source>… and %1 more</source>
        <translation>… 另有 %1 个</translation>
    </message>
    <message numerus="yes">
        <source>%n point(s) read from %1:</source>
        <translation>
            <numerusform>从 %1 读取了 %n 个点：</numerusform>
        </translation>
    </message>
    <message>
        <source>At least 3 (PA, PB, PC) are needed.</source>
        <translation>至少需要 3 个（PA、PB、PC）。</translation>
    </message>
    <message>
        <source>Point clouds (%1);;All files (*)</source>
        <translation>点云 (%1);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Open the scan of the cone blocks</source>
        <translation>打开锥块的扫描</translation>
    </message>
    <message>
        <source>CSV (*.csv *.txt)</source>
        <translation>CSV (*.csv *.txt)</translation>
    </message>
    <message>
        <source>No scan: open the scan of the cone blocks first.</source>
        <translation>无扫描：请先打开锥块的扫描。</translation>
    </message>
    <message>
        <source>Finding the blocks and fitting the cones…</source>
        <translation>正在寻找块并拟合锥…</translation>
    </message>
    <message>
        <source>Not calibrated: %1</source>
        <translation>未标定：%1</translation>
    </message>
    <message numerus="yes">
        <source>%n cone(s) fitted</source>
        <translation>
            <numerusform>已拟合 %n 个锥</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>; base_T_camera from %n taught point(s), residual RMS %1 mm</source>
        <translation>
            <numerusform>；base_T_camera 由 %n 个示教点求得，残差 RMS %1 mm</numerusform>
        </translation>
    </message>
    <message>
        <source>; no taught points: the user frame in the camera only</source>
        <translation>；无示教点：仅相机中的用户坐标系</translation>
    </message>
    <message>
        <source>(unmatched)</source>
        <translation>（未匹配）</translation>
    </message>
    <message>
        <source>checkpoint</source>
        <translation>检查点</translation>
    </message>
    <message>
        <source>fit</source>
        <translation>拟合</translation>
    </message>
    <message>
        <source>mean |Δ|</source>
        <translation>平均 |Δ|</translation>
    </message>
    <message>
        <source>Fit</source>
        <translation>拟合</translation>
    </message>
    <message>
        <source>RMS</source>
        <translation>RMS</translation>
    </message>
    <message>
        <source>base_T_ucs, base_T_camera: need the taught points.</source>
        <translation>base_T_ucs、base_T_camera：需要示教点。</translation>
    </message>
    <message>
        <source>Save the user frame calibration</source>
        <translation>保存用户坐标系标定</translation>
    </message>
    <message>
        <source>JSON (*.json)</source>
        <translation>JSON (*.json)</translation>
    </message>
    <message>
        <source>Saved %1.</source>
        <translation>已保存 %1。</translation>
    </message>
    <message>
        <source>&lt;b&gt;Residuals and checkpoints&lt;/b&gt; (user frame, camera − robot, as in Li et al. 2025, table 2)</source>
        <translation>&lt;b&gt;残差和检查点&lt;/b&gt;（用户坐标系，相机 − 机器人，同 Li 等 2025 表 2）</translation>
    </message>
</context>
<context>
    <name>wb::WeldStandards</name>
    <message>
        <source>every check within its limits</source>
        <translation>所有检查均在限值内</translation>
    </message>
    <message>
        <source>pass</source>
        <translation>合格</translation>
    </message>
    <message>
        <source>fail</source>
        <translation>不合格</translation>
    </message>
    <message>
        <source>not graded</source>
        <translation>未评级</translation>
    </message>
    <message>
        <source>not measured</source>
        <translation>未测量</translation>
    </message>
    <message>
        <source>not checked</source>
        <translation>未检查</translation>
    </message>
    <message>
        <source>unlimited</source>
        <translation>不限</translation>
    </message>
    <message>
        <source>statically loaded</source>
        <translation>静载</translation>
    </message>
    <message>
        <source>Excessive convexity</source>
        <translation>凸度过大</translation>
    </message>
    <message>
        <source>Excessive throat thickness</source>
        <translation>焊喉厚度过大</translation>
    </message>
    <message>
        <source>Throat thickness too small</source>
        <translation>焊喉厚度过小</translation>
    </message>
    <message>
        <source>Excessive asymmetry of fillet weld (unequal legs)</source>
        <translation>角焊缝不对称过大（焊脚不等）</translation>
    </message>
    <message>
        <source>Incorrect weld toe</source>
        <translation>焊趾过渡不良</translation>
    </message>
    <message>
        <source>Undersized fillet weld (smaller leg under the nominal size)</source>
        <translation>角焊缝尺寸不足（较小焊脚小于公称尺寸）</translation>
    </message>
</context>
<context>
    <name>wb::Workbench</name>
    <message>
        <source>Apply %1</source>
        <translation>应用 %1</translation>
    </message>
    <message>
        <source>Delete layer %1</source>
        <translation>删除图层 %1</translation>
    </message>
    <message>
        <source>Suggest threshold</source>
        <translation>建议阈值</translation>
    </message>
    <message>
        <source>3 × the robust sigma (1.4826 · MAD) of the distances near the plane, or the valley of the histogram when it is nearer.</source>
        <translation>平面附近距离的稳健标准差（1.4826 · MAD）的 3 倍；若直方图谷值更近，则取谷值。</translation>
    </message>
    <message>
        <source>Apply (new layer)</source>
        <translation>应用（新图层）</translation>
    </message>
    <message>
        <source>Makes a new layer from the kept points; the original layer stays.</source>
        <translation>用保留的点创建新图层；原图层保持不变。</translation>
    </message>
    <message>
        <source>Layers</source>
        <translation>图层</translation>
    </message>
    <message>
        <source>%1 ms</source>
        <translation>%1 ms</translation>
    </message>
    <message>
        <source>Inliers %1, outliers %2; keeps %3</source>
        <translation>内点 %1，外点 %2；保留 %3</translation>
    </message>
    <message>
        <source>%1 clusters, %2 points in them, %3 unassigned</source>
        <translation>%1 个聚类，其中 %2 个点，%3 个未分配</translation>
    </message>
    <message>
        <source>%1 points in, %2 out</source>
        <translation>输入 %1 个点，输出 %2 个</translation>
    </message>
    <message>
        <source>Kept %1, removed %2</source>
        <translation>保留 %1，移除 %2</translation>
    </message>
    <message>
        <source>The result is empty: no point is kept with these values.</source>
        <translation>结果为空：使用这些值不会保留任何点。</translation>
    </message>
    <message>
        <source>Suggested %1 mm (noise sigma %2 mm, valley at %3 mm)</source>
        <translation>建议 %1 mm（噪声 sigma %2 mm，谷值位于 %3 mm）</translation>
    </message>
    <message>
        <source>Suggested %1 mm (3 × noise sigma %2 mm)</source>
        <translation>建议 %1 mm（3 × 噪声 sigma %2 mm）</translation>
    </message>
    <message>
        <source>The preview is not ready yet; apply again when the counts are shown.</source>
        <translation>预览尚未完成；显示计数后请再次应用。</translation>
    </message>
    <message>
        <source>The result is empty: nothing to apply.</source>
        <translation>结果为空：没有可应用的内容。</translation>
    </message>
    <message>
        <source>%1 (%2 points)</source>
        <translation>%1（%2 个点）</translation>
    </message>
    <message>
        <source>Saved the recipe (%1 stages) to %2</source>
        <translation>已将配方（%1 个步骤）保存到 %2</translation>
    </message>
    <message numerus="yes">
        <source>; %n model(s)</source>
        <translation>
            <numerusform>；%n 个模型</numerusform>
        </translation>
    </message>
    <message>
        <source>Run a preview first: the suggestion needs the distances to a model.</source>
        <translation>请先运行预览：建议值需要到模型的距离。</translation>
    </message>
    <message>
        <source>No suggestion: the distances show no noise level (too few points near the model).</source>
        <translation>无法建议：距离中看不出噪声水平（模型附近的点太少）。</translation>
    </message>
    <message>
        <source>Distance to the model</source>
        <translation>到模型的距离</translation>
    </message>
    <message>
        <source>mm</source>
        <translation>mm</translation>
    </message>
    <message>
        <source>Show all distances</source>
        <translation>显示全部距离</translation>
    </message>
    <message>
        <source>Off: the histogram spans %1 times the threshold on each side of the model, the band itself; the points beyond are counted above it. On: the histogram spans every distance.</source>
        <translation>关闭：直方图在模型两侧各覆盖阈值的 %1 倍，即内点带本身；超出范围的点数显示在其上方。开启：直方图覆盖全部距离。</translation>
    </message>
    <message>
        <source>Could not save %1</source>
        <translation>无法保存 %1</translation>
    </message>
    <message>
        <source>Could not save the layer to %1.</source>
        <translation>无法将图层保存到 %1。</translation>
    </message>
    <message>
        <source>PCD, binary (*.pcd)</source>
        <translation>PCD，二进制 (*.pcd)</translation>
    </message>
    <message>
        <source>PLY, binary (*.ply)</source>
        <translation>PLY，二进制 (*.ply)</translation>
    </message>
    <message>
        <source>Save layer as cloud</source>
        <translation>将图层另存为点云</translation>
    </message>
    <message>
        <source>Saved layer %1 (%2 points) to %3</source>
        <translation>已将图层 %1（%2 个点）保存到 %3</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Stops the preview; change a value to run it again.</source>
        <translation>停止预览；修改任一数值即可重新运行。</translation>
    </message>
    <message>
        <source>Computing the preview</source>
        <translation>正在计算预览</translation>
    </message>
    <message>
        <source>Preview cancelled; change a value to run it again.</source>
        <translation>预览已取消；修改任一数值即可重新运行。</translation>
    </message>
    <message>
        <source>Applying as soon as the preview is ready…</source>
        <translation>预览就绪后立即应用…</translation>
    </message>
</context>
</TS>
