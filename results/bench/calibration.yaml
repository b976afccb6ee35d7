format: rigidcal-calibration
version: 1
meta:
  generator: "rigidcal calibrate"
  version: "0.1.0"
  source_revision: "db6dcac395e5"
  dataset: "/tmp/rigidcal-bench-5021"
  arm_method: "rigidcal"
  marker_poses: "images (depth-aligned, centre on the depth plane)"
  dataset_provenance.generator: "rigidcal simulate"
  dataset_provenance.version: "0.1.0"
  dataset_provenance.source_revision: "db6dcac395e5"
  dataset_provenance.seed: "7"
  dataset_provenance.config.cell.board.aruco_dictionary: "DICT_4X4_50"
  dataset_provenance.config.cell.board.marker_id: "0"
  dataset_provenance.config.cell.board.marker_size_m: "0.03"
  dataset_provenance.config.cell.board.dot_radius_m: "0.05"
  dataset_provenance.config.cell.board.above_height_m: "0.03"
  dataset_provenance.config.cell.board.dot_angles_deg: "[0, 45, 90, 135, 180, 225, 270, 315]"
  dataset_provenance.config.cell.board_size_m: "0.22"
  dataset_provenance.config.cell.dot_diameter_m: "0.005"
  dataset_provenance.config.cell.ring_outer_diameter_m: "0.015"
  dataset_provenance.config.cell.ring_tube_diameter_m: "0.003"
  dataset_provenance.config.cell.psm1_marker_diameter_m: "0.006"
  dataset_provenance.config.cell.ring_locations_m: "[[-0.07, 0.07], [0, 0.07], [0.07, 0.07], [-0.07, 0], [0, 0], [0.07, 0], [-0.07, -0.07], [0, -0.07], [0.07, -0.07]]"
  dataset_provenance.config.cell.arms.ECM: "{rcm_m: [0, 0, 0.25], vertical: true, yaw_deg: 0}"
  dataset_provenance.config.cell.arms.PSM1: "{rcm_m: [0, -0.11, 0.1], vertical: false, yaw_deg: 0}"
  dataset_provenance.config.cell.arms.PSM2: "{rcm_m: [0, 0.11, 0.1], vertical: false, yaw_deg: 0}"
  dataset_provenance.config.cell.camera_mount: "{p_KC_m: [0.1, 0, -0.12], rpy_KC_deg: [0, -10, 0]}"
  dataset_provenance.config.cell.adapter: "{p_KA_m: [0, 0, 0.03]}"
  dataset_provenance.config.camera: "{width_px: 1280, height_px: 720, fovy_deg: 42.76}"
  dataset_provenance.config.noise.kinematic_error_mean_mm: "1.02"
  dataset_provenance.config.noise.joint_noise_rad: "7.7e-06"
  dataset_provenance.config.noise.joint_noise_m: "1.3e-06"
  dataset_provenance.config.noise.base_position_jitter_mm: "10"
  dataset_provenance.config.noise.base_rotation_jitter_deg: "1"
  dataset_provenance.config.noise.touch_placement_mm: "0.25"
  dataset_provenance.config.noise.adapter_tolerance_mm: "0.1"
  dataset_provenance.config.noise.depth_subpixel: "0.08"
  dataset_provenance.config.noise.depth_focal_px: "640"
  dataset_provenance.config.noise.depth_baseline_m: "0.05"
  dataset_provenance.config.noise.depth_scale_bias: "-0.0193"
  dataset_provenance.config.noise.depth_quantisation_mm: "1"
  dataset_provenance.config.noise.disparity_search_px: "126"
  dataset_provenance.config.noise.grazing_margin_deg: "5"
  dataset_provenance.config.noise.depth_edge_jump_mm: "10"
  dataset_provenance.config.noise.color_noise_sigma: "2"
  dataset_provenance.config.procedure.ecm_calibration_jp: "[0, 0, 0, 0]"
  dataset_provenance.config.procedure.ecm_further_jp: "[[0.12, 0, 0, 0.2], [0, 0.12, 0, -0.2], [-0.1, -0.08, 0.02, 0.3], [0.08, -0.12, 0, -0.3]]"
  dataset_provenance.config.procedure.park_jp.PSM1: "[0, 0, 0, 0, 0, 0]"
  dataset_provenance.config.procedure.park_jp.PSM2: "[0, 0, 0, 0, 0, 0]"
  dataset_provenance.predicted.touch_fle_m: "0.0003535533905932738"
  dataset_provenance.predicted.touch_systematic_m: "0.0011067"
arms:
  PSM1:
    X_WB:
      matrix:
        - [-0.003194598354991037, 0.9999919778680761, -0.0024163486593459242, -0.01410580443122774]
        - [-0.6815741812632219, -0.0039455224822997955, -0.7317383878735011, -0.1186233272710978]
        - [-0.7317420515295804, -0.0006906893910442975, 0.6815813179448554, 0.09863367840928221]
        - [0, 0, 0, 1]
      translation_m: [-0.01410580443122774, -0.1186233272710978, 0.09863367840928221]
      quaternion_xyzw: [0.2824754883978667, 0.28181011245510507, -0.6497540763208313, 0.6470010040771893]
    method: rigidcal
    by_method:
      rigidcal:
        usable: true
        reason: ""
        X_WB:
          matrix:
            - [-0.003194598354991037, 0.9999919778680761, -0.0024163486593459242, -0.01410580443122774]
            - [-0.6815741812632219, -0.0039455224822997955, -0.7317383878735011, -0.1186233272710978]
            - [-0.7317420515295804, -0.0006906893910442975, 0.6815813179448554, 0.09863367840928221]
            - [0, 0, 0, 1]
          translation_m: [-0.01410580443122774, -0.1186233272710978, 0.09863367840928221]
          quaternion_xyzw: [0.2824754883978667, 0.28181011245510507, -0.6497540763208313, 0.6470010040771893]
        diagnostics:
          dots_used: 8
          plane_rms_mm: 0.05190110385194063
          singular_value_1_mm: 100.80608139825644
          singular_value_2_mm: 99.71147267809782
          singular_value_3_mm: 0.1467984899390979
          layout_rms_mm: 0.4386766206226456
          layout_max_mm: 0.5883362240922541
          above_distance_mm: 30.155766937230723
          fle_estimate_mm: 0.4896911926774546
          predicted_tre_centre_mm: 0.17313198151477818
          predicted_tre_dot_1_mm: 0.34626396302955637
      rigidcal_procrustes:
        usable: true
        reason: ""
        X_WB:
          matrix:
            - [-0.0016651861886913262, 0.999998310789916, -0.0007781852424066094, -0.013840173785157797]
            - [-0.681581206453031, -0.0017043921460959677, -0.7317404963902461, -0.11865442983392967]
            - [-0.7317405866596358, -0.0006880877319317477, 0.6815828932494455, 0.09863389822188626]
            - [0, 0, 0, 1]
          translation_m: [-0.013840173785157797, -0.11865442983392967, 0.09863389822188626]
          quaternion_xyzw: [0.2821596678779406, 0.282124928353181, -0.6490285955919495, 0.647729363799932]
        diagnostics:
          dots_used: 8
          plane_rms_mm: 0.05190110385194063
          singular_value_1_mm: 100.80608139825644
          singular_value_2_mm: 99.71147267809782
          singular_value_3_mm: 0.1467984899390979
          layout_rms_mm: 0.42408501286817596
          layout_max_mm: 0.6147740002098095
          above_distance_mm: 30.155766937230723
          fle_estimate_mm: 0.4896911926774546
          predicted_tre_centre_mm: 0.1731319815147782
          predicted_tre_dot_1_mm: 0.2448455963387273
  PSM2:
    X_WB:
      matrix:
        - [-0.002260618427875084, -0.9999938103159094, -0.0026960961023419177, -0.0023863768380565182]
        - [0.6725496010931233, -0.0035156287113059324, 0.7400436976451086, 0.12469243046816354]
        - [-0.7400485954812728, -0.00014030193780943185, 0.6725533857186077, 0.11813285178674376]
        - [0, 0, 0, 1]
      translation_m: [-0.0023863768380565182, 0.12469243046816354, 0.11813285178674376]
      quaternion_xyzw: [-0.2866625300614048, 0.28556593109033584, 0.647751810660879, 0.6455186168073364]
    method: rigidcal
    by_method:
      rigidcal:
        usable: true
        reason: ""
        X_WB:
          matrix:
            - [-0.002260618427875084, -0.9999938103159094, -0.0026960961023419177, -0.0023863768380565182]
            - [0.6725496010931233, -0.0035156287113059324, 0.7400436976451086, 0.12469243046816354]
            - [-0.7400485954812728, -0.00014030193780943185, 0.6725533857186077, 0.11813285178674376]
            - [0, 0, 0, 1]
          translation_m: [-0.0023863768380565182, 0.12469243046816354, 0.11813285178674376]
          quaternion_xyzw: [-0.2866625300614048, 0.28556593109033584, 0.647751810660879, 0.6455186168073364]
        diagnostics:
          dots_used: 8
          plane_rms_mm: 0.009654117818177588
          singular_value_1_mm: 100.86557505046096
          singular_value_2_mm: 99.80169695068359
          singular_value_3_mm: 0.027305968702429
          layout_rms_mm: 0.42140281947867364
          layout_max_mm: 0.5402734081436233
          above_distance_mm: 29.973381125448817
          fle_estimate_mm: 0.47639397126428334
          predicted_tre_centre_mm: 0.16843070379868202
          predicted_tre_dot_1_mm: 0.336861407597364
      rigidcal_procrustes:
        usable: true
        reason: ""
        X_WB:
          matrix:
            - [-0.001108158675948156, -0.9999983668270758, -0.001427700084764838, -0.0021726568191212207]
            - [0.6725529126691417, -0.0018018632314490413, 0.7400468451045181, 0.12469626921146278]
            - [-0.7400482090003353, -0.00014011451841602283, 0.6725538110243062, 0.11813292381393312]
            - [0, 0, 0, 1]
          translation_m: [-0.0021726568191212207, 0.12469626921146278, 0.11813292381393312]
          quaternion_xyzw: [-0.2864174809308934, 0.2858113383073675, 0.6471985462228161, 0.6460734844266767]
        diagnostics:
          dots_used: 8
          plane_rms_mm: 0.009654117818177588
          singular_value_1_mm: 100.86557505046096
          singular_value_2_mm: 99.80169695068359
          singular_value_3_mm: 0.027305968702429
          layout_rms_mm: 0.4125692813246232
          layout_max_mm: 0.5520641366369579
          above_distance_mm: 29.973381125448817
          fle_estimate_mm: 0.47639397126428334
          predicted_tre_centre_mm: 0.16843070379868202
          predicted_tre_dot_1_mm: 0.23819698563214167
  ECM:
    X_WB:
      matrix:
        - [0.9999138509151781, -0.010603912469231286, -0.007736135231788263, -0.016222748615094627]
        - [0.01064010615669156, 0.9999325690906893, 0.004652463075441678, -0.0010401421948579284]
        - [0.007686279265936718, -0.004734375570114309, 0.9999592525693273, 0.23259903487325415]
        - [0, 0, 0, 1]
      translation_m: [-0.016222748615094627, -0.0010401421948579284, 0.23259903487325415]
      quaternion_xyzw: [-0.0023467666672217498, -0.003855697284034303, 0.005311133670413785, 0.9999757087768676]
    method: rigidcal
    by_method:
      rigidcal:
        usable: true
        reason: ""
        X_WB:
          matrix:
            - [0.9999138509151781, -0.010603912469231286, -0.007736135231788263, -0.016222748615094627]
            - [0.01064010615669156, 0.9999325690906893, 0.004652463075441678, -0.0010401421948579284]
            - [0.007686279265936718, -0.004734375570114309, 0.9999592525693273, 0.23259903487325415]
            - [0, 0, 0, 1]
          translation_m: [-0.016222748615094627, -0.0010401421948579284, 0.23259903487325415]
          quaternion_xyzw: [-0.0023467666672217498, -0.003855697284034303, 0.005311133670413785, 0.9999757087768676]
        diagnostics:
          dots_used: 8
          plane_rms_mm: 0.006777980022510813
          singular_value_1_mm: 99.85217576001803
          singular_value_2_mm: 99.6493199125941
          singular_value_3_mm: 0.01917102254665738
          layout_rms_mm: 0.24529518766378564
          layout_max_mm: 0.36381978420980654
          above_distance_mm: 30.01464864772092
          fle_estimate_mm: 0.27012269399850125
          predicted_tre_centre_mm: 0.09550279433935949
          predicted_tre_dot_1_mm: 0.19100558867871897
      rigidcal_procrustes:
        usable: true
        reason: ""
        X_WB:
          matrix:
            - [0.9998970328575908, -0.012081454867638453, -0.007743521864550621, -0.016221314966824996]
            - [0.012117628122097546, 0.9999158055364774, 0.004641651325919399, -0.0010639673972182748]
            - [0.007686792001876053, -0.004735006506656266, 0.9999592456405917, 0.23259902709707972]
            - [0, 0, 0, 1]
          translation_m: [-0.016221314966824996, -0.0010639673972182748, 0.23259902709707972]
          quaternion_xyzw: [-0.0023442312450611927, -0.0038576883717684166, 0.006049943109717305, 0.9999715100984953]
        diagnostics:
          dots_used: 8
          plane_rms_mm: 0.006777980022510813
          singular_value_1_mm: 99.85217576001803
          singular_value_2_mm: 99.6493199125941
          singular_value_3_mm: 0.01917102254665738
          layout_rms_mm: 0.2339331151413924
          layout_max_mm: 0.32922536792687473
          above_distance_mm: 30.01464864772092
          fle_estimate_mm: 0.27012269399850125
          predicted_tre_centre_mm: 0.09550279433935949
          predicted_tre_dot_1_mm: 0.13506134699925063
camera:
  usable: true
  reason: ""
  X_WC:
    matrix:
      - [0.9858709742383811, 0.004598498840596023, -0.16744335150336198, 0.08148182287087458]
      - [0.0035212994189430503, -0.9999711563511188, -0.006729555424295415, 0.00034022069881018595]
      - [-0.16746946767894003, 0.006044855185986636, -0.9858587308134532, 0.34578583528155865]
      - [0, 0, 0, 1]
    translation_m: [0.08148182287087458, 0.00034022069881018595, 0.34578583528155865]
    quaternion_xyzw: [0.9964563288728404, 0.0020371686205064125, -0.0840259651823238, 0.003204959976703659]
  diagnostics:
    dots_used: 8
    plane_rms_mm: 1.8832160700637487e-14
    singular_value_1_mm: 100.00000000000003
    singular_value_2_mm: 100
    singular_value_3_mm: 5.3265394143262296e-14
    layout_rms_mm: 3.04199935554158e-14
    layout_max_mm: 5.763878168445255e-14
    above_distance_mm: 29.99999999999999
    marker_pose_source: "images (depth-aligned, centre on the depth plane)"
    marker_found: true
    corner_reprojection_rms_px: 0.059442088352624295
    marker_side_px: 74.12953280052311
    viewing_angle_deg: 13.403183096863607
    depth_valid_fraction: 1
    plane_inliers: 60043
    plane_rms_mm: 0.42318267070446147
    expected_depth_rms_mm: 0.4260093396081045
    depth_correction_mm: 7.722551763407913
    depth_correction_deg: 0.1892629927015205
hand_eye:
  rigidcal:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9845344263933108, -0.005990803985016838, -0.17508875895958723, 0.09858204336689363]
        - [0.006135050659597021, 0.9999811404715204, 0.00028258570713385073, 0.00019170649736301257]
        - [0.17508376395257066, -0.0013523937632230114, 0.9845526124241964, -0.11313189083466588]
        - [0, 0, 0, 1]
      translation_m: [0.09858204336689363, 0.00019170649736301257, -0.11313189083466588]
      quaternion_xyzw: [-0.0004103344958163666, -0.08788359012639044, 0.003043253167487267, 0.9961260185449715]
    diagnostics:
      captures_used: 1
  rigidcal_procrustes:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9845229692407677, -0.007468357499074339, -0.17509639252025835, 0.09858135350730174]
        - [0.0075916702088380415, 0.9999711822632162, 3.444626985871918e-05, 0.00031232321796699405]
        - [0.17509108938144907, -0.0013631872106516301, 0.9845512948241171, -0.11313128236370684]
        - [0, 0, 0, 1]
      translation_m: [0.09858135350730174, 0.00031232321796699405, -0.11313128236370684]
      quaternion_xyzw: [-0.00035076824041389295, -0.08788759610765802, 0.0037796600420304414, 0.9961231658695752]
    diagnostics:
      captures_used: 1
  tsai:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9876844708956246, 0.0261710585107479, -0.15425453525928284, 0.0951583635409641]
        - [-0.02830699230685768, 0.999531195348878, -0.011666349513984394, 0.0024001857200548447]
        - [0.15387689929995932, 0.015889154189885533, 0.987962263773754, -0.11873519496742942]
        - [0, 0, 0, 1]
      translation_m: [0.0951583635409641, 0.0024001857200548447, -0.11873519496742942]
      quaternion_xyzw: [0.006910350443223509, -0.07727299120569202, -0.013661968464053978, 0.9968924127028774]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: 2.3027072322590088
      rotation_residual_deg: 0.5498415020474678
      translation_residual_mm: 3.2132479698002974
  opencv_tsai:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9876844708956246, 0.02617105851074782, -0.1542545352592829, 0.09509902169463776]
        - [-0.028306992306857685, 0.999531195348878, -0.011666349513984571, 0.0025408874995827835]
        - [0.15387689929995935, 0.015889154189885707, 0.9879622637737538, -0.11893509009030287]
        - [0, 0, 0, 1]
      translation_m: [0.09509902169463776, 0.0025408874995827835, -0.11893509009030287]
      quaternion_xyzw: [0.006910350443223596, -0.07727299120569203, -0.013661968464053958, 0.9968924127028774]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.5498415020474683
      translation_residual_mm: 3.2138008640724873
  opencv_park:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9876807242314096, 0.026030673892525405, -0.15430227152709103, 0.09510083612362007]
        - [-0.028174334682545266, 0.9995342950256857, -0.011721771739858777, 0.0025547391838076465]
        - [0.15392528657408827, 0.015924731841580997, 0.9879541533233505, -0.11892913818275391]
        - [0, 0, 0, 1]
      translation_m: [0.09510083612362007, 0.0025547391838076465, -0.11892913818275391]
      quaternion_xyzw: [0.006933178967521638, -0.07729718214611063, -0.013593510089981456, 0.9968913146101291]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.5498405235839318
      translation_residual_mm: 3.2141737356919378
  opencv_horaud:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9876834853351152, 0.026051233547733928, -0.15428112660633742, 0.09510065321481143]
        - [-0.028191125235544102, 0.9995340976687599, -0.011698207360604177, 0.002552220682525662]
        - [0.15390449393774425, 0.015903484779734526, 0.9879577348842549, -0.11893125213247377]
        - [0, 0, 0, 1]
      translation_m: [0.09510065321481143, 0.002552220682525662, -0.11893125213247377]
      quaternion_xyzw: [0.006921935822087329, -0.07728660532296316, -0.01360286624557208, 0.996892085168717]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.5498401472814038
      translation_residual_mm: 3.2142870338714418
  opencv_andreff:
    usable: false
    reason: "OpenCV 4.6's solution does not fit the motions: RMS residual 0.551278 degrees and 26.1101 mm, against at most 1.65952 degrees and 9.73974 mm (3 times the project's Tsai-Lenz on the same captures)"
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.5512775015923415
      translation_residual_mm: 26.110079877620407
  opencv_daniilidis:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9876760629855175, 0.026548894603907983, -0.15424380311940802, 0.09472742195709324]
        - [-0.02869671488714392, 0.9995195167323515, -0.011714701268595666, 0.002397012757755412]
        - [0.15385867918357446, 0.015996620469244424, 0.9879633672224132, -0.11994170743299555]
        - [0, 0, 0, 1]
      translation_m: [0.09472742195709324, 0.002397012757755412, -0.11994170743299555]
      quaternion_xyzw: [0.006949442976828444, -0.07726591506676934, -0.013854489385612463, 0.9968900324183558]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.5498669562348771
      translation_residual_mm: 3.2203082309411974
  opencv_shah:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9876834189204409, 0.026052151002923712, -0.15428139686219244, 0.09441001060103081]
        - [-0.028191968820847194, 0.999534080583097, -0.011697634244039967, 0.0023449998330730875]
        - [0.1539047656300247, 0.01590305571340994, 0.9879576994666034, -0.12068943174503917]
        - [0, 0, 0, 1]
      translation_m: [0.09441001060103081, 0.0023449998330730875, -0.12068943174503917]
      quaternion_xyzw: [0.006921684598794403, -0.07728674238841444, -0.013603308081724597, 0.9968920702576258]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.5498401474891973
      translation_residual_mm: 3.243281251363345
  opencv_li:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9876730282338642, 0.026015122087467646, -0.15435414708430123, 0.09867297096406227]
        - [-0.028150530598036738, 0.9995356346360853, -0.01166459256411985, 0.004792738538812494]
        - [0.15397901456496257, 0.01586595460134896, 0.9879467265790148, -0.11824251873860128]
        - [0, 0, 0, 1]
      translation_m: [0.09867297096406227, 0.004792738538812494, -0.11824251873860128]
      quaternion_xyzw: [0.006904111433849683, -0.07732379941390297, -0.013583663985326877, 0.9968895863445666]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.5498430739786083
      translation_residual_mm: 3.5960866900405404
  tsai_depth:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9848969863108692, -0.002955815608969217, -0.17311611568497554, 0.09878394004192886]
        - [0.002677583066558307, 0.999994721154434, -0.0018407096968642111, 9.363794946117693e-05]
        - [0.1731206426301894, 0.001349376653208315, 0.9848997016336017, -0.11707586821526436]
        - [0, 0, 0, 1]
      translation_m: [0.09878394004192886, 9.363794946117693e-05, -0.11707586821526436]
      quaternion_xyzw: [0.0008005502534763892, -0.08688790653762302, 0.001413698014012876, 0.9962167697216937]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: 2.305036042543932
      rotation_residual_deg: 0.27412776680886747
      translation_residual_mm: 0.3511593258524905
