format: rigidcal-calibration
version: 1
meta:
  generator: "rigidcal calibrate"
  version: "0.1.0"
  source_revision: "8f7bcf4046a3"
  dataset: "/tmp/rigidcal-bench-27926"
  arm_method: "rigidcal"
  camera_method: "rigidcal"
  dataset_provenance.generator: "rigidcal simulate"
  dataset_provenance.version: "0.1.0"
  dataset_provenance.source_revision: "8f7bcf4046a3"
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
  dataset_provenance.config.cell.arms.PSM1: "{rcm_m: [0, -0.1, 0.09], vertical: false, yaw_deg: 0}"
  dataset_provenance.config.cell.arms.PSM2: "{rcm_m: [0, 0.1, 0.09], vertical: false, yaw_deg: 0}"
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
  dataset_provenance.config.noise.depth_scale_bias: "-0.002"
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
  dataset_provenance.predicted.camera_depth_plane_m: "0.0007243854071637388"
  plausibility.reach_margin_m: "0.05"
  plausibility.max_camera_offset_m: "0.5"
  plausibility.max_adapter_offset_m: "0.1"
  plausibility.touch_error_m: "0.00272"
  plausibility.layout_rms_factor: "3"
  plausibility.layout_max_factor: "4"
  plausibility.max_hand_eye_rotation_residual_deg: "5"
  plausibility.max_hand_eye_translation_residual_m: "0.03"
  plausibility.disagreement_factor: "3"
  plausibility.max_camera_disagreement_m: "0.025"
  plausibility.max_hand_eye_disagreement_m: "0.1"
arms:
  PSM1:
    X_WB:
      matrix:
        - [-0.003295997010928723, 0.9999901342715934, -0.0029778789741716264, -0.01411660929751064]
        - [-0.6783006069652715, -0.004423780125020629, -0.7347712002793453, -0.10862746667794412]
        - [-0.734777124708063, -0.0004019065641874977, 0.6783084958017742, 0.08866002191499554]
        - [0, 0, 0, 1]
      translation_m: [-0.01411660929751064, -0.10862746667794412, 0.08866002191499554]
      quaternion_xyzw: [0.28408594091943273, 0.2830917347275146, -0.6492357570516514, 0.6462562801756407]
    method: rigidcal
    by_method:
      rigidcal:
        usable: true
        reason: ""
        X_WB:
          matrix:
            - [-0.003295997010928723, 0.9999901342715934, -0.0029778789741716264, -0.01411660929751064]
            - [-0.6783006069652715, -0.004423780125020629, -0.7347712002793453, -0.10862746667794412]
            - [-0.734777124708063, -0.0004019065641874977, 0.6783084958017742, 0.08866002191499554]
            - [0, 0, 0, 1]
          translation_m: [-0.01411660929751064, -0.10862746667794412, 0.08866002191499554]
          quaternion_xyzw: [0.28408594091943273, 0.2830917347275146, -0.6492357570516514, 0.6462562801756407]
        diagnostics:
          dots_used: 8
          plane_rms_mm: 0.06431963450623976
          singular_value_1_mm: 100.90039206104721
          singular_value_2_mm: 99.70679985717348
          singular_value_3_mm: 0.1819233988912096
          layout_rms_mm: 0.46348269570263534
          layout_max_mm: 0.6392558537504388
          above_distance_mm: 30.17728157807547
          fle_estimate_mm: 0.5179160794655596
          predicted_tre_centre_mm: 0.18311098593782404
          predicted_tre_dot_1_mm: 0.3662219718756481
      rigidcal_procrustes:
        usable: true
        reason: ""
        X_WB:
          matrix:
            - [-0.0017119042324452711, 0.9999977329445452, -0.0012662897260080908, -0.01386349878797102]
            - [-0.6783082707509069, -0.0020916408978199907, -0.7347744653084171, -0.10865987353225208]
            - [-0.7347754481573362, -0.0003989287227360042, 0.6783103136773468, 0.08866025009103486]
            - [0, 0, 0, 1]
          translation_m: [-0.01386349878797102, -0.10865987353225208, 0.08866025009103486]
          quaternion_xyzw: [0.2837558030190874, 0.2834210426456012, -0.6484816610374602, 0.647013672295084]
        diagnostics:
          dots_used: 8
          plane_rms_mm: 0.06431963450623976
          singular_value_1_mm: 100.90039206104721
          singular_value_2_mm: 99.70679985717348
          singular_value_3_mm: 0.1819233988912096
          layout_rms_mm: 0.4485284818456147
          layout_max_mm: 0.6499547242154855
          above_distance_mm: 30.17728157807547
          fle_estimate_mm: 0.5179160794655596
          predicted_tre_centre_mm: 0.18311098593782404
          predicted_tre_dot_1_mm: 0.2589580397327798
  PSM2:
    X_WB:
      matrix:
        - [-0.002273409532337512, -0.9999934163342545, -0.002828232176600828, -0.0023678041644157296]
        - [0.6687607720130607, -0.0036230934379684145, 0.7434688312299547, 0.11469107900766018]
        - [-0.7434741834291178, -0.0002012016059417411, 0.6687646058908324, 0.10813739903168582]
        - [0, 0, 0, 1]
      translation_m: [-0.0023678041644157296, 0.11469107900766018, 0.10813739903168582]
      quaternion_xyzw: [-0.28835094850494186, 0.28717838976998983, 0.6470434894311856, 0.6447612160560928]
    method: rigidcal
    by_method:
      rigidcal:
        usable: true
        reason: ""
        X_WB:
          matrix:
            - [-0.002273409532337512, -0.9999934163342545, -0.002828232176600828, -0.0023678041644157296]
            - [0.6687607720130607, -0.0036230934379684145, 0.7434688312299547, 0.11469107900766018]
            - [-0.7434741834291178, -0.0002012016059417411, 0.6687646058908324, 0.10813739903168582]
            - [0, 0, 0, 1]
          translation_m: [-0.0023678041644157296, 0.11469107900766018, 0.10813739903168582]
          quaternion_xyzw: [-0.28835094850494186, 0.28717838976998983, 0.6470434894311856, 0.6447612160560928]
        diagnostics:
          dots_used: 8
          plane_rms_mm: 0.011391864486969971
          singular_value_1_mm: 100.89407850172005
          singular_value_2_mm: 99.8260311016649
          singular_value_3_mm: 0.03222105851637871
          layout_rms_mm: 0.42818873821724995
          layout_max_mm: 0.5529158917851649
          above_distance_mm: 29.970267236468665
          fle_estimate_mm: 0.48365088517450894
          predicted_tre_centre_mm: 0.17099641031688578
          predicted_tre_dot_1_mm: 0.34199282063377157
      rigidcal_procrustes:
        usable: true
        reason: ""
        X_WB:
          matrix:
            - [-0.0010863486153192554, -0.9999982725084099, -0.001508252923823894, -0.002164173740343577]
            - [0.6687642823759175, -0.0018478584717032676, 0.7434722052890025, 0.11469502486505644]
            - [-0.743473707984963, -0.00020099568349841304, 0.668765134509736, 0.10813748098169344]
            - [0, 0, 0, 1]
          translation_m: [-0.002164173740343577, 0.11469502486505644, 0.10813748098169344]
          quaternion_xyzw: [-0.28809563314403425, 0.28743406010504413, 0.6464710630795393, 0.6453353638657022]
        diagnostics:
          dots_used: 8
          plane_rms_mm: 0.011391864486969971
          singular_value_1_mm: 100.89407850172005
          singular_value_2_mm: 99.8260311016649
          singular_value_3_mm: 0.03222105851637871
          layout_rms_mm: 0.41885395312395524
          layout_max_mm: 0.5682437401365302
          above_distance_mm: 29.970267236468665
          fle_estimate_mm: 0.48365088517450894
          predicted_tre_centre_mm: 0.17099641031688578
          predicted_tre_dot_1_mm: 0.24182544258725447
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
  X_WC:
    matrix:
      - [0.985865555065765, 0.004645301461748416, -0.16747396367555384, 0.08292980208635856]
      - [0.0035620486174577515, -0.999970752533802, -0.00676800462682999, 0.0003601756842531276]
      - [-0.1675005049082483, 0.006075792237346737, -0.9858532677859168, 0.3518266537656346]
      - [0, 0, 0, 1]
    translation_m: [0.08292980208635856, 0.0003601756842531276, 0.3518266537656346]
    quaternion_xyzw: [0.9964549131026306, 0.0020591373406076145, -0.08404155174989368, 0.003222372807663068]
  method: rigidcal
  by_method:
    rigidcal:
      usable: true
      reason: ""
      X_WC:
        matrix:
          - [0.985865555065765, 0.004645301461748416, -0.16747396367555384, 0.08292980208635856]
          - [0.0035620486174577515, -0.999970752533802, -0.00676800462682999, 0.0003601756842531276]
          - [-0.1675005049082483, 0.006075792237346737, -0.9858532677859168, 0.3518266537656346]
          - [0, 0, 0, 1]
        translation_m: [0.08292980208635856, 0.0003601756842531276, 0.3518266537656346]
        quaternion_xyzw: [0.9964549131026306, 0.0020591373406076145, -0.08404155174989368, 0.003222372807663068]
      diagnostics:
        dots_used: 8
        plane_rms_mm: 7.340634190821366e-15
        singular_value_1_mm: 100.00000000000004
        singular_value_2_mm: 100.00000000000001
        singular_value_3_mm: 2.0762448858158457e-14
        layout_rms_mm: 3.0288142924908156e-14
        layout_max_mm: 5.721958498152797e-14
        above_distance_mm: 30.00000000000001
        marker_pose_source: "images: marker aligned on the depth plane (method.md Step 2.2)"
        marker_found: true
        corner_reprojection_rms_px: 0.07282809374006237
        marker_side_px: 74.02773644329861
        viewing_angle_deg: 13.578311737290402
        depth_valid_fraction: 1
        depth_plane_inliers: 60045
        depth_plane_rms_mm: 0.4234933407767469
        expected_depth_rms_mm: 0.43394623322864934
        depth_correction_mm: 1.5055700542417918
        depth_correction_deg: 0.37436211606580005
    rigidcal_colour_range:
      usable: true
      reason: ""
      X_WC:
        matrix:
          - [0.9858655550657649, 0.004645301461748571, -0.16747396367555376, 0.08327521704454321]
          - [0.0035620486174578634, -0.9999707525338019, -0.006768004626830265, 0.0003616758695398799]
          - [-0.16750050490824822, 0.00607579223734699, -0.9858532677859168, 0.3532920640987277]
          - [0, 0, 0, 1]
        translation_m: [0.08327521704454321, 0.0003616758695398799, 0.3532920640987277]
        quaternion_xyzw: [0.9964549131026305, 0.0020591373406076813, -0.08404155174989364, 0.0032223728076632005]
      diagnostics:
        dots_used: 8
        plane_rms_mm: 5.541991315928847e-14
        singular_value_1_mm: 100.00000000000001
        singular_value_2_mm: 100.00000000000001
        singular_value_3_mm: 1.5675118563080983e-13
        layout_rms_mm: 4.263498120322753e-14
        layout_max_mm: 6.088854689467823e-14
        above_distance_mm: 30.00000000000006
        marker_pose_source: "images: orientation from the depth plane, range from the colour pose"
        marker_found: true
        corner_reprojection_rms_px: 0.07282809374006237
        marker_side_px: 74.02773644329861
        viewing_angle_deg: 13.578311737290402
        depth_valid_fraction: 1
        depth_plane_inliers: 60045
        depth_plane_rms_mm: 0.4234933407767469
        expected_depth_rms_mm: 0.43394623322864934
        depth_correction_mm: 0
        depth_correction_deg: 0.37436211606580005
hand_eye:
  rigidcal:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9845292021886555, -0.005943762976753016, -0.1751197353796727, 0.10007660687844784]
        - [0.006094099690757126, 0.999981379366052, 0.0003207337331747103, 0.00021572639450424032]
        - [0.17511456817389442, -0.0013829688516602185, 0.9845470915148885, -0.1191613379836127]
        - [0, 0, 0, 1]
      translation_m: [0.10007660687844784, 0.00021572639450424032, -0.1191613379836127]
      quaternion_xyzw: [-0.00042758265721212454, -0.08789921168945206, 0.00302117362052798, 0.9961247001592717]
    diagnostics:
      captures_used: 1
      arm_method: "rigidcal"
      camera_method: "rigidcal"
  rigidcal_procrustes:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9845178053191374, -0.007421316665126522, -0.17512742523244235, 0.10007592525727889]
        - [0.007550711896191782, 0.9999714903368927, 7.254842427016194e-05, 0.0003384867115964027]
        - [0.17512189400371814, -0.0013937619484938597, 0.9845457732722136, -0.11916071854988897]
        - [0, 0, 0, 1]
      translation_m: [0.10007592525727889, 0.0003384867115964027, -0.11916071854988897]
      quaternion_xyzw: [-0.0003680047658521826, -0.08790323052303256, 0.003757579546173503, 0.9961218636452375]
    diagnostics:
      captures_used: 1
      arm_method: "rigidcal_procrustes"
      camera_method: "rigidcal"
  tsai:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9872473800654338, 0.023290203866524806, -0.15748071932078622, 0.09628579123191665]
        - [-0.024880408494873826, 0.9996573457131441, -0.008133660607585774, 0.0017731121325725713]
        - [0.157237323263482, 0.011948119751948205, 0.9874885653045955, -0.12200635049324685]
        - [0, 0, 0, 1]
      translation_m: [0.09628579123191665, 0.0017731121325725713, -0.12200635049324685]
      quaternion_xyzw: [0.005036592292766872, -0.07893256669954864, -0.012081385744371878, 0.9967940222386937]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: 2.291872805574683
      rotation_residual_deg: 0.6214449712172883
      translation_residual_mm: 3.7191319302595236
  opencv_tsai:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.987247380065434, 0.023290203866524903, -0.15748071932078622, 0.09621751792359216]
        - [-0.02488040849487394, 0.9996573457131441, -0.00813366060758592, 0.0019141223614525561]
        - [0.15723732326348205, 0.011948119751948375, 0.9874885653045955, -0.12232202821642388]
        - [0, 0, 0, 1]
      translation_m: [0.09621751792359216, 0.0019141223614525561, -0.12232202821642388]
      quaternion_xyzw: [0.005036592292766952, -0.07893256669954865, -0.01208138574437193, 0.9967940222386937]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.6214449712172883
      translation_residual_mm: 3.7197947997874476
  opencv_park:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9872427131529969, 0.023140990890561097, -0.157531964587871, 0.0962200537778548]
        - [-0.02473624021385412, 0.999660601233987, -0.008173173225456631, 0.0019287491364721257]
        - [0.15728936310632577, 0.011965654227574035, 0.9874800653038588, -0.122315652187376]
        - [0, 0, 0, 1]
      translation_m: [0.0962200537778548, 0.0019287491364721257, -0.122315652187376]
      quaternion_xyzw: [0.005050906234138373, -0.07895856947972614, -0.01200781950302587, 0.9967927793291396]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.6214438983251541
      translation_residual_mm: 3.7201664972785573
  opencv_horaud:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9872458373396032, 0.023163637812901153, -0.15750905541872343, 0.09621955032036522]
        - [-0.0247567856601227, 0.9996602006192765, -0.008159954755179796, 0.0019261356941061986]
        - [0.15726651970271513, 0.011955299289460477, 0.987483829031896, -0.1223179951730445]
        - [0, 0, 0, 1]
      translation_m: [0.09621955032036522, 0.0019261356941061986, -0.1223179951730445]
      quaternion_xyzw: [0.005044989802532353, -0.0789470301021154, -0.012018642529590819, 0.9967935928504426]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.6214436612733908
      translation_residual_mm: 3.7202131132479748
  opencv_andreff:
    usable: false
    reason: "OpenCV 4.6's solution does not fit the motions: RMS residual 0.623518 degrees and 29.2368 mm, against at most 1.87433 degrees and 11.2574 mm (3 times the project's Tsai-Lenz on the same captures)"
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.6235180151645515
      translation_residual_mm: 29.23677980398159
  opencv_daniilidis:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9872373692360759, 0.02362715601005823, -0.15749328329394982, 0.09579023794050132]
        - [-0.025231564140822095, 0.9996480407764629, -0.008195287840389812, 0.0017207091428530722]
        - [0.15724422073589714, 0.012064496286858798, 0.9874860520404857, -0.1228008355965622]
        - [0, 0, 0, 1]
      translation_m: [0.09579023794050132, 0.0017207091428530722, -0.1228008355965622]
      quaternion_xyzw: [0.005081250316785644, -0.07893766448898344, -0.012253999632231883, 0.9967912848301073]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.6214668195413582
      translation_residual_mm: 3.7235267740464297
  opencv_shah:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9872457611590395, 0.023164833828048726, -0.15750935701483704, 0.09540792779372625]
        - [-0.02475790281215552, 0.9996601779543677, -0.008159341921104318, 0.0015760845713467515]
        - [0.15726682206318143, 0.011954877078435927, 0.9874837859895154, -0.1229817586040884]
        - [0, 0, 0, 1]
      translation_m: [0.09540792779372625, 0.0015760845713467515, -0.1229817586040884]
      quaternion_xyzw: [0.00504473029894424, -0.07894718298617878, -0.01201922289613579, 0.9967935750574091]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.6214436615198322
      translation_residual_mm: 3.7391493236730264
  opencv_li:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9872311223608202, 0.023117582846529483, -0.15760802138701235, 0.10021978555574573]
        - [-0.024702134769112427, 0.9996620236242244, -0.008102040568234783, 0.004329635899778085]
        - [0.15736745400508864, 0.011891841188586478, 0.9874685152110427, -0.12022205288895038]
        - [0, 0, 0, 1]
      translation_m: [0.10021978555574573, 0.004329635899778085, -0.12022205288895038]
      quaternion_xyzw: [0.00501456691931099, -0.07899744624410517, -0.011993427637651233, 0.9967900557785585]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.6214489891667334
      translation_residual_mm: 4.141255968042139
  rigidcal_colour_range:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9845292021886554, -0.005943762976752858, -0.17511973537967263, 0.10043328744952326]
        - [0.006094099690757015, 0.9999813793660519, 0.00032073373317498613, 0.00022483168975688398]
        - [0.17511456817389434, -0.0013829688516604707, 0.9845470915148885, -0.12062401951150778]
        - [0, 0, 0, 1]
      translation_m: [0.10043328744952326, 0.00022483168975688398, -0.12062401951150778]
      quaternion_xyzw: [-0.00042758265721225703, -0.08789921168945203, 0.0030211736205279127, 0.9961247001592717]
    diagnostics:
      captures_used: 1
      arm_method: "rigidcal"
      camera_method: "rigidcal_colour_range"
  tsai_depth:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9849101468465589, -0.002634082219980174, -0.17304642223850847, 0.10061999305070601]
        - [0.002390154342740261, 0.9999958346583783, -0.0016179703677878933, 0.00015086082123428463]
        - [0.17304996330802186, 0.0011799477749223192, 0.9849123402223879, -0.11909133644048073]
        - [0, 0, 0, 1]
      translation_m: [0.10061999305070601, 0.00015086082123428463, -0.11909133644048073]
      quaternion_xyzw: [0.0007021334973860082, -0.08685238567453343, 0.0012608248739044425, 0.9962201465699392]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: 2.304241615276324
      rotation_residual_deg: 0.2662144823354531
      translation_residual_mm: 0.19723227423288334
