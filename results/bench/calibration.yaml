format: rigidcal-calibration
version: 1
meta:
  generator: "rigidcal calibrate"
  version: "0.1.0"
  source_revision: "13fbad925840"
  dataset: "/tmp/rigidcal-bench-13214"
  arm_method: "rigidcal"
  camera_method: "rigidcal"
  dataset_provenance.generator: "rigidcal simulate"
  dataset_provenance.version: "0.1.0"
  dataset_provenance.source_revision: "13fbad925840"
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
  dataset_provenance.predicted.camera_depth_plane_m: "0.00699031917913008"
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
      - [0.985885347298888, 0.004533863275726099, -0.16736046745019537, 0.0814546548960152]
      - [0.0034514999419808776, -0.999971210805462, -0.0067575667520700135, 0.00034864811645857413]
      - [-0.16738628716087048, 0.006084541400565721, -0.9858726130826656, 0.3457906073730188]
      - [0, 0, 0, 1]
    translation_m: [0.0814546548960152, 0.00034864811645857413, 0.3457906073730188]
    quaternion_xyzw: [0.9964598801741864, 0.0020034331980107152, -0.08398400208359377, 0.003221933067287884]
  method: rigidcal
  by_method:
    rigidcal:
      usable: true
      reason: ""
      X_WC:
        matrix:
          - [0.985885347298888, 0.004533863275726099, -0.16736046745019537, 0.0814546548960152]
          - [0.0034514999419808776, -0.999971210805462, -0.0067575667520700135, 0.00034864811645857413]
          - [-0.16738628716087048, 0.006084541400565721, -0.9858726130826656, 0.3457906073730188]
          - [0, 0, 0, 1]
        translation_m: [0.0814546548960152, 0.00034864811645857413, 0.3457906073730188]
        quaternion_xyzw: [0.9964598801741864, 0.0020034331980107152, -0.08398400208359377, 0.003221933067287884]
      diagnostics:
        dots_used: 8
        plane_rms_mm: 1.77482888247468e-14
        singular_value_1_mm: 99.99999999999999
        singular_value_2_mm: 99.99999999999999
        singular_value_3_mm: 5.0199741529743536e-14
        layout_rms_mm: 4.051485776664789e-14
        layout_max_mm: 5.721958498152797e-14
        above_distance_mm: 29.99999999999997
        marker_pose_source: "images: marker aligned on the depth plane (method.md Step 2.2)"
        marker_found: true
        corner_reprojection_rms_px: 0.061040680059171744
        marker_side_px: 74.11634234258995
        viewing_angle_deg: 13.439849581196462
        depth_valid_fraction: 1
        plane_inliers: 60055
        plane_rms_mm: 0.42330215553822204
        expected_depth_rms_mm: 0.4260093396081045
        depth_correction_mm: 7.71595828752268
        depth_correction_deg: 0.21677588152223504
    rigidcal_colour_range:
      usable: true
      reason: ""
      X_WC:
        matrix:
          - [0.985885347298888, 0.004533863275726108, -0.1673604674501954, 0.08322380857692593]
          - [0.003451499941980887, -0.999971210805462, -0.006757566752070013, 0.00035622057624448353]
          - [-0.1673862871608705, 0.006084541400565719, -0.9858726130826656, 0.35330100351476545]
          - [0, 0, 0, 1]
        translation_m: [0.08322380857692593, 0.00035622057624448353, 0.35330100351476545]
        quaternion_xyzw: [0.9964598801741864, 0.00200343319801072, -0.08398400208359379, 0.0032219330672878833]
      diagnostics:
        dots_used: 8
        plane_rms_mm: 1.8063121692535467e-14
        singular_value_1_mm: 99.99999999999999
        singular_value_2_mm: 99.99999999999999
        singular_value_3_mm: 5.109022335275863e-14
        layout_rms_mm: 4.4853157131827334e-14
        layout_max_mm: 5.737981392668491e-14
        above_distance_mm: 29.99999999999997
        marker_pose_source: "images: orientation from the depth plane, range from the colour pose"
        marker_found: true
        corner_reprojection_rms_px: 0.061040680059171744
        marker_side_px: 74.11634234258995
        viewing_angle_deg: 13.439849581196462
        depth_valid_fraction: 1
        plane_inliers: 60055
        plane_rms_mm: 0.42330215553822204
        expected_depth_rms_mm: 0.4260093396081045
        depth_correction_mm: 3.469446951953614e-15
        depth_correction_deg: 0.21677588152223504
hand_eye:
  rigidcal:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9845486960956397, -0.006055129089137564, -0.17500628682447522, 0.09855500409668744]
        - [0.0062053919475146485, 0.9999806978816663, 0.0003114078891532845, 0.00018301429539938508]
        - [0.17500102321744956, -0.0013925788342447956, 0.9845672666694929, -0.11313691244544574]
        - [0, 0, 0, 1]
      translation_m: [0.09855500409668744, 0.00018301429539938508, -0.11313691244544574]
      quaternion_xyzw: [-0.0004276518678230594, -0.08784181111027688, 0.0030770396563608218, 0.9961295925539506]
    diagnostics:
      captures_used: 1
      arm_method: "rigidcal"
      camera_method: "rigidcal"
  rigidcal_procrustes:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9845371356138545, -0.0075326815766757725, -0.17501396317302978, 0.09855432714797419]
        - [0.00766203161641537, 0.9999706441956987, 6.339043844019558e-05, 0.00030359101839646206]
        - [0.17500834799738918, -0.0014033727598331243, 0.9845659493787712, -0.11313630408405384]
        - [0, 0, 0, 1]
      translation_m: [0.09855432714797419, 0.00030359101839646206, -0.11313630408405384]
      quaternion_xyzw: [-0.0003681166201587605, -0.087845829728953, 0.0038134488726653663, 0.996126714980118]
    diagnostics:
      captures_used: 1
      arm_method: "rigidcal_procrustes"
      camera_method: "rigidcal"
  tsai:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9876034176899036, 0.023194706284620573, -0.15524656185433613, 0.09544202631012626]
        - [-0.025490173283929732, 0.9995929774624953, -0.012811341601053263, 0.0029845648068975543]
        - [0.1548862176992429, 0.016609786513794383, 0.9877926779232518, -0.11929090612888221]
        - [0, 0, 0, 1]
      translation_m: [0.09544202631012626, 0.0029845648068975543, -0.11929090612888221]
      quaternion_xyzw: [0.0073783857339631605, -0.07777673471119104, -0.012209450958715092, 0.9968687317139167]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: 2.300925020303661
      rotation_residual_deg: 0.5369181658269834
      translation_residual_mm: 3.086706847964949
  opencv_tsai:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9876034176899036, 0.023194706284620545, -0.15524656185433613, 0.09539336831886257]
        - [-0.02549017328392969, 0.9995929774624952, -0.01281134160105318, 0.0031352171070653835]
        - [0.1548862176992429, 0.016609786513794297, 0.9877926779232518, -0.11947922903262799]
        - [0, 0, 0, 1]
      translation_m: [0.09539336831886257, 0.0031352171070653835, -0.11947922903262799]
      quaternion_xyzw: [0.007378385733963118, -0.07777673471119104, -0.012209450958715075, 0.9968687317139165]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.5369181658269835
      translation_residual_mm: 3.0873024167149636
  opencv_park:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9875998752635591, 0.023067499283910553, -0.1552880447947887, 0.09539480853112527]
        - [-0.025370763880642577, 0.999595308067373, -0.012866407027414706, 0.0031478546558113274]
        - [0.15492840514093653, 0.016646638293338706, 0.9877854416390313, -0.11947410561679529]
        - [0, 0, 0, 1]
      translation_m: [0.09539480853112527, 0.0031478546558113274, -0.11947410561679529]
      quaternion_xyzw: [0.007401445081020635, -0.0777978006835468, -0.012147616104542094, 0.9968676723830956]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.5369173639789871
      translation_residual_mm: 3.08760008347734
  opencv_horaud:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9876022968024925, 0.02308471469613751, -0.1552700850062225, 0.095394772891571]
        - [-0.025383972749976915, 0.9995952932704563, -0.012841479625768164, 0.0031456567149451865]
        - [0.15491080426448653, 0.0166236463794356, 0.9877885892756514, -0.11947586630573111]
        - [0, 0, 0, 1]
      translation_m: [0.095394772891571, 0.0031456567149451865, -0.11947586630573111]
      quaternion_xyzw: [0.007389422446728562, -0.07778882823438152, -0.012155237582032937, 0.9968683688617821]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.5369169966509667
      translation_residual_mm: 3.087726296334799
  opencv_andreff:
    usable: false
    reason: "OpenCV 4.6's solution does not fit the motions: RMS residual 0.538248 degrees and 25.6426 mm, against at most 1.62075 degrees and 9.36012 mm (3 times the project's Tsai-Lenz on the same captures)"
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.5382478277498031
      translation_residual_mm: 25.64263429255584
  opencv_daniilidis:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9875983121269551, 0.023544110931174027, -0.15522644338014624, 0.09500816855689848]
        - [-0.025850694378428837, 0.999583127738763, -0.01285738465415374, 0.0029675082130750778]
        - [0.1548590180911084, 0.016710642730079897, 0.9877952414014786, -0.1203193425943443]
        - [0, 0, 0, 1]
      translation_m: [0.09500816855689848, 0.0029675082130750778, -0.1203193425943443]
      quaternion_xyzw: [0.0074152374660828, -0.07776498924697606, -0.012387509190313412, 0.9968671778711541]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.5369404268475603
      translation_residual_mm: 3.0928424719099095
  opencv_shah:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9876022301728481, 0.023085560962506815, -0.15527038298614262, 0.09468179508458371]
        - [-0.025384755842938075, 0.9995952798165363, -0.012840978907214723, 0.0028989053685594384]
        - [0.15491110072687297, 0.016623280168110433, 0.9877885489455935, -0.12091043600876807]
        - [0, 0, 0, 1]
      translation_m: [0.09468179508458371, 0.0028989053685594384, -0.12091043600876807]
      quaternion_xyzw: [0.00738920514532057, -0.07778897849003827, -0.012155646385625565, 0.9968683537627948]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.5369169968388202
      translation_residual_mm: 3.112922410157003
  opencv_li:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9875932906035931, 0.023055939518316748, -0.15533163234735514, 0.0988430557856145]
        - [-0.025350144798985508, 0.9995966220092911, -0.012804820431550339, 0.00529322898297638]
        - [0.15497374782019274, 0.016583634117451135, 0.9877793886116586, -0.11851862004733915]
        - [0, 0, 0, 1]
      translation_m: [0.0988430557856145, 0.00529322898297638, -0.11851862004733915]
      quaternion_xyzw: [0.007370210014707063, -0.07782021394541311, -0.01213956340621039, 0.9968662524662653]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.5369194049811317
      translation_residual_mm: 3.4626188436362493
  rigidcal_colour_range:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9845486960956397, -0.006055129089137555, -0.17500628682447525, 0.1003818941991923]
        - [0.006205391947514638, 0.9999806978816663, 0.00031140788915328364, 0.00022978407454271772]
        - [0.1750010232174496, -0.0013925788342447937, 0.9845672666694929, -0.12063333141959062]
        - [0, 0, 0, 1]
      translation_m: [0.1003818941991923, 0.00022978407454271772, -0.12063333141959062]
      quaternion_xyzw: [-0.00042765186782305867, -0.0878418111102769, 0.003077039656360817, 0.9961295925539506]
    diagnostics:
      captures_used: 1
      arm_method: "rigidcal"
      camera_method: "rigidcal_colour_range"
  tsai_depth:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9849237537828134, -0.002784254286051646, -0.17296660707328024, 0.09876778234638756]
        - [0.002500440577533486, 0.9999951464563352, -0.0018587255555087697, 9.747289640805665e-05]
        - [0.17297094273689478, 0.0013982102284994218, 0.9849259352747631, -0.11694656570133447]
        - [0, 0, 0, 1]
      translation_m: [0.09876778234638756, 9.747289640805665e-05, -0.11694656570133447]
      quaternion_xyzw: [0.0008173205789397768, -0.08681223617491778, 0.0013261820778393957, 0.9962234733625172]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: 2.30555812491401
      rotation_residual_deg: 0.2758937924395304
      translation_residual_mm: 0.34887765876584126
