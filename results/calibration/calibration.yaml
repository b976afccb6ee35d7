format: rigidcal-calibration
version: 1
meta:
  generator: "rigidcal calibrate"
  version: "0.1.0"
  source_revision: "17c49832fc70"
  dataset: "../../../../tmp/tmp.RQkc6f5bUA/dataset"
  arm_method: "rigidcal"
  camera_method: "rigidcal"
  dataset_provenance.generator: "rigidcal simulate"
  dataset_provenance.version: "0.1.0"
  dataset_provenance.source_revision: "17c49832fc70"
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
  dataset_provenance.config.cell.charuco.aruco_dictionary: "DICT_5X5_100"
  dataset_provenance.config.cell.charuco.squares_x: "8"
  dataset_provenance.config.cell.charuco.squares_y: "6"
  dataset_provenance.config.cell.charuco.square_length_m: "0.025"
  dataset_provenance.config.cell.charuco.marker_length_m: "0.0185"
  dataset_provenance.config.cell.charuco.p_WT_m: "[-0.1, 0.075, 0.003]"
  dataset_provenance.config.cell.charuco.yaw_deg: "0"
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
  dataset_provenance.config.procedure.charuco_captures: "15"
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
        - [0.9999138509151783, -0.010603912469231272, -0.0077361352317884035, -0.01622274861509466]
        - [0.010640106156691543, 0.9999325690906893, 0.004652463075441482, -0.0010401421948579733]
        - [0.00768627926593686, -0.004734375570114115, 0.9999592525693274, 0.23259903487325417]
        - [0, 0, 0, 1]
      translation_m: [-0.01622274861509466, -0.0010401421948579733, 0.23259903487325417]
      quaternion_xyzw: [-0.002346766667221652, -0.0038556972840343732, 0.005311133670413778, 0.9999757087768676]
    method: rigidcal
    by_method:
      rigidcal:
        usable: true
        reason: ""
        X_WB:
          matrix:
            - [0.9999138509151783, -0.010603912469231272, -0.0077361352317884035, -0.01622274861509466]
            - [0.010640106156691543, 0.9999325690906893, 0.004652463075441482, -0.0010401421948579733]
            - [0.00768627926593686, -0.004734375570114115, 0.9999592525693274, 0.23259903487325417]
            - [0, 0, 0, 1]
          translation_m: [-0.01622274861509466, -0.0010401421948579733, 0.23259903487325417]
          quaternion_xyzw: [-0.002346766667221652, -0.0038556972840343732, 0.005311133670413778, 0.9999757087768676]
        diagnostics:
          dots_used: 8
          plane_rms_mm: 0.006777980022511406
          singular_value_1_mm: 99.85217576001803
          singular_value_2_mm: 99.64931991259411
          singular_value_3_mm: 0.019171022546659054
          layout_rms_mm: 0.24529518766378802
          layout_max_mm: 0.36381978420980615
          above_distance_mm: 30.014648647720925
          fle_estimate_mm: 0.2701226939985135
          predicted_tre_centre_mm: 0.09550279433936382
          predicted_tre_dot_1_mm: 0.19100558867872763
      rigidcal_procrustes:
        usable: true
        reason: ""
        X_WB:
          matrix:
            - [0.9998970328575905, -0.012081454867638564, -0.007743521864550761, -0.016221314966825023]
            - [0.012117628122097546, 0.999915805536477, 0.0046416513259192, -0.0010639673972183197]
            - [0.007686792001876196, -0.004735006506656069, 0.9999592456405918, 0.23259902709707975]
            - [0, 0, 0, 1]
          translation_m: [-0.016221314966825023, -0.0010639673972183197, 0.23259902709707975]
          quaternion_xyzw: [-0.002344231245061094, -0.003857688371768487, 0.006049943109717333, 0.9999715100984952]
        diagnostics:
          dots_used: 8
          plane_rms_mm: 0.006777980022511406
          singular_value_1_mm: 99.85217576001803
          singular_value_2_mm: 99.64931991259411
          singular_value_3_mm: 0.019171022546659054
          layout_rms_mm: 0.23393311514140303
          layout_max_mm: 0.32922536792688684
          above_distance_mm: 30.014648647720925
          fle_estimate_mm: 0.2701226939985135
          predicted_tre_centre_mm: 0.09550279433936383
          predicted_tre_dot_1_mm: 0.13506134699925676
camera:
  X_WC:
    matrix:
      - [0.9858850011908941, 0.004785811485454571, -0.1673554912013839, 0.08288669284556308]
      - [0.0037083570338368285, -0.9999703420959645, -0.006750038265771468, 0.0003562916073309094]
      - [-0.16738283219894562, 0.006034147570740814, -0.9858735094058233, 0.3518353754745362]
      - [0, 0, 0, 1]
    translation_m: [0.08288669284556308, 0.0003562916073309094, 0.3518353754745362]
    quaternion_xyzw: [0.9964598402209546, 0.002131086516594564, -0.08398189015979428, 0.0032074011717515686]
  method: rigidcal
  by_method:
    rigidcal:
      usable: true
      reason: ""
      X_WC:
        matrix:
          - [0.9858850011908941, 0.004785811485454571, -0.1673554912013839, 0.08288669284556308]
          - [0.0037083570338368285, -0.9999703420959645, -0.006750038265771468, 0.0003562916073309094]
          - [-0.16738283219894562, 0.006034147570740814, -0.9858735094058233, 0.3518353754745362]
          - [0, 0, 0, 1]
        translation_m: [0.08288669284556308, 0.0003562916073309094, 0.3518353754745362]
        quaternion_xyzw: [0.9964598402209546, 0.002131086516594564, -0.08398189015979428, 0.0032074011717515686]
      diagnostics:
        dots_used: 8
        plane_rms_mm: 7.904784253227108e-15
        singular_value_1_mm: 100.00000000000001
        singular_value_2_mm: 99.99999999999999
        singular_value_3_mm: 2.235810619709411e-14
        layout_rms_mm: 4.497912093302062e-14
        layout_max_mm: 5.730282160217531e-14
        above_distance_mm: 29.999999999999993
        marker_pose_source: "images: marker aligned on the depth plane (method.md Step 2.2)"
        marker_found: true
        corner_reprojection_rms_px: 0.07032879167793796
        marker_side_px: 74.03500154945321
        viewing_angle_deg: 13.549463469554182
        depth_valid_fraction: 1
        depth_plane_inliers: 60030
        depth_plane_rms_mm: 0.42445220312088305
        expected_depth_rms_mm: 0.4352936966458202
        depth_correction_mm: 1.532779090160653
        depth_correction_deg: 0.34829774594117796
    rigidcal_colour_range:
      usable: true
      reason: ""
      X_WC:
        matrix:
          - [0.9858850011908942, 0.004785811485454537, -0.16735549120138396, 0.08323816879093338]
          - [0.0037083570338368368, -0.9999703420959645, -0.006750038265771209, 0.0003578024400738666]
          - [-0.16738283219894567, 0.006034147570740558, -0.9858735094058234, 0.3533273118392797]
          - [0, 0, 0, 1]
        translation_m: [0.08323816879093338, 0.0003578024400738666, 0.3533273118392797]
        quaternion_xyzw: [0.9964598402209547, 0.0021310865165945574, -0.0839818901597943, 0.003207401171751439]
      diagnostics:
        dots_used: 8
        plane_rms_mm: 8.892869438080884e-15
        singular_value_1_mm: 99.99999999999999
        singular_value_2_mm: 99.99999999999999
        singular_value_3_mm: 2.5152833135494383e-14
        layout_rms_mm: 3.5606992553603996e-14
        layout_max_mm: 5.763878168445255e-14
        above_distance_mm: 29.999999999999996
        marker_pose_source: "images: orientation from the depth plane, range from the colour pose"
        marker_found: true
        corner_reprojection_rms_px: 0.07032879167793796
        marker_side_px: 74.03500154945321
        viewing_angle_deg: 13.549463469554182
        depth_valid_fraction: 1
        depth_plane_inliers: 60030
        depth_plane_rms_mm: 0.42445220312088305
        expected_depth_rms_mm: 0.4352936966458202
        depth_correction_mm: 5.5621156516815874e-14
        depth_correction_deg: 0.34829774594117796
hand_eye:
  rigidcal:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.984551108476258, -0.005803581241386219, -0.17500123783261445, 0.1000335271749963]
        - [0.005948564872464128, 0.9999822609444032, 0.0003039284084518073, 0.00021919460452171505]
        - [0.17499636960271697, -0.001340239267447482, 0.9845681664489135, -0.11917037521612395]
        - [0, 0, 0, 1]
      translation_m: [0.1000335271749963, 0.00021919460452171505, -0.11917037521612395]
      quaternion_xyzw: [-0.0004126387466120419, -0.08783932208759407, 0.0029494502984729813, 0.9961302043244115]
    diagnostics:
      captures_used: 1
      arm_method: "rigidcal"
      camera_method: "rigidcal"
  rigidcal_procrustes:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9845399275140467, -0.007281136706881852, -0.17500890314178377, 0.10003284054422634]
        - [0.007405208336305437, 0.9999725795053696, 5.591843594670524e-05, 0.00034189116629846066]
        - [0.17500369716131853, -0.0013510313213468779, 0.9845668492764915, -0.11916975614309869]
        - [0, 0, 0, 1]
      translation_m: [0.10003284054422634, 0.00034189116629846066, -0.11916975614309869]
      quaternion_xyzw: [-0.0003531048657749061, -0.08784333030291962, 0.0036858600446216926, 0.996127421103333]
    diagnostics:
      captures_used: 1
      arm_method: "rigidcal_procrustes"
      camera_method: "rigidcal"
  tsai:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9871108582817503, 0.02766193806776067, -0.15762921887962691, 0.09649994952736872]
        - [-0.02895154713262959, 0.9995634593395858, -0.005890557843437459, 0.0008017038577064102]
        - [0.1573974630700669, 0.010378243368466952, 0.987480800159523, -0.12211396800769717]
        - [0, 0, 0, 1]
      translation_m: [0.09649994952736872, 0.0008017038577064102, -0.12211396800769717]
      quaternion_xyzw: [0.004080403859958048, -0.07901234222941465, -0.014199318101466244, 0.9967641543741502]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: 2.292236269075811
      rotation_residual_deg: 0.6071377955376039
      translation_residual_mm: 3.6912317940595245
  opencv_tsai:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9871108582817505, 0.027661938067760752, -0.15762921887962691, 0.09643483658338968]
        - [-0.02895154713262965, 0.9995634593395859, -0.005890557843437342, 0.000947392456248506]
        - [0.15739746307006694, 0.010378243368466846, 0.987480800159523, -0.12241990482448507]
        - [0, 0, 0, 1]
      translation_m: [0.09643483658338968, 0.000947392456248506, -0.12241990482448507]
      quaternion_xyzw: [0.004080403859957993, -0.07901234222941465, -0.01419931810146628, 0.9967641543741502]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.6071377955376038
      translation_residual_mm: 3.691893895719498
  opencv_park:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9871067408263317, 0.027516274394823514, -0.15768048978439275, 0.09643755090726532]
        - [-0.028810171653339656, 0.9995673372637419, -0.005925561979177152, 0.0009616508275434588]
        - [0.1574492179228663, 0.01039196414990215, 0.9874724051114462, -0.12241340645559456]
        - [0, 0, 0, 1]
      translation_m: [0.09643755090726532, 0.0009616508275434588, -0.12241340645559456]
      quaternion_xyzw: [0.004092629079784585, -0.07903826814582923, -0.014127340703123919, 0.9967630715472859]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.6071367407459717
      translation_residual_mm: 3.692409917430441
  opencv_horaud:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9871097093058233, 0.027539213483313094, -0.1576579002615903, 0.09643695609133655]
        - [-0.02883156585618672, 0.9995667796068007, -0.005915565633978787, 0.000959063810459352]
        - [0.1574266896191793, 0.010384836407476474, 0.9874760718965987, -0.12241576056893771]
        - [0, 0, 0, 1]
      translation_m: [0.09643695609133655, 0.000959063810459352, -0.12241576056893771]
      quaternion_xyzw: [0.004088331029402922, -0.07902689163249861, -0.014138449207521943, 0.9967638337150408]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.6071365240301279
      translation_residual_mm: 3.692413847631609
  opencv_andreff:
    usable: false
    reason: "OpenCV 4.6's solution does not fit the motions: RMS residual 0.609129 degrees and 28.8235 mm, against at most 1.83141 degrees and 11.1737 mm (3 times the project's Tsai-Lenz on the same captures)"
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.6091289084304572
      translation_residual_mm: 28.823521300119616
  opencv_daniilidis:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9870984358391798, 0.028057896446834506, -0.15763702741051472, 0.09598866888271747]
        - [-0.029361363352368115, 0.9995511791581544, -0.005945635847704699, 0.0007635604167558009]
        - [0.1573994545922408, 0.010497365884925999, 0.9874792235807005, -0.12287699288051232]
        - [0, 0, 0, 1]
      translation_m: [0.09598866888271747, 0.0007635604167558009, -0.12287699288051232]
      quaternion_xyzw: [0.004124109004529341, -0.07901506144127525, -0.014401463322926699, 0.9967608588044119]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.6071651196619863
      translation_residual_mm: 3.6949655795100225
  opencv_shah:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9871096408184402, 0.027540284385399124, -0.15765814200117068, 0.0955962930431166]
        - [-0.028832571026945475, 0.9995667536502907, -0.0059150524084835565, 0.0006388601393124734]
        - [0.15742693496116253, 0.010384494835585595, 0.9874760363754369, -0.12304538981063001]
        - [0, 0, 0, 1]
      translation_m: [0.0955962930431166, 0.0006388601393124734, -0.12304538981063001]
      quaternion_xyzw: [0.004088116703090471, -0.07902701509043195, -0.014138970142006008, 0.9967638174166646]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.6071365242146916
      translation_residual_mm: 3.7116445723400346
  opencv_li:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9870955529728196, 0.027492707808989714, -0.1577546205935444, 0.100325018174863]
        - [-0.02877773078389184, 0.999568618116938, -0.005866846403749196, 0.0033370098675254032]
        - [0.1575252726143127, 0.0103309579964709, 0.9874609155782631, -0.12033728422873127]
        - [0, 0, 0, 1]
      translation_m: [0.100325018174863, 0.0033370098675254032, -0.12033728422873127]
      quaternion_xyzw: [0.0040626123867101415, -0.07907614932116888, -0.01411333136174596, 0.9967603882914916]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.6071413524725047
      translation_residual_mm: 4.099565239402093
  rigidcal_colour_range:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9845511084762582, -0.005803581241386255, -0.1750012378326145, 0.10039647249796131]
        - [0.005948564872464122, 0.9999822609444032, 0.0003039284084515471, 0.000228479195629351]
        - [0.17499636960271703, -0.0013402392674472263, 0.9845681664489137, -0.12065953478720404]
        - [0, 0, 0, 1]
      translation_m: [0.10039647249796131, 0.000228479195629351, -0.12065953478720404]
      quaternion_xyzw: [-0.00041263874661191243, -0.0878393220875941, 0.0029494502984729887, 0.9961302043244115]
    diagnostics:
      captures_used: 1
      arm_method: "rigidcal"
      camera_method: "rigidcal_colour_range"
  tsai_depth:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9849362726924685, -0.0024013339593448348, -0.17290104779868443, 0.10056032509638302]
        - [0.002165604909237291, 0.9999964507177496, -0.0015520010567928514, 0.00010870059646773608]
        - [0.17290416099690703, 0.0011541867781672205, 0.9849379772162493, -0.11916002291716828]
        - [0, 0, 0, 1]
      translation_m: [0.10056032509638302, 0.00010870059646773608, -0.11916002291716828]
      quaternion_xyzw: [0.0006791094296157042, -0.08677874280178284, 0.0011460591205334264, 0.9962267187526225]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: 2.304023878510337
      rotation_residual_deg: 0.26548560203716126
      translation_residual_mm: 0.17367244448508212
  tsai_charuco:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9848413107636181, -0.0005342713241967576, -0.17345693173681861, 0.09990762134746835]
        - [0.0009446150014520047, 0.9999969474860972, 0.002283138407358303, -0.0010228715780792271]
        - [0.17345518244174268, -0.002412379041581945, 0.9848388092025322, -0.11743472252291381]
        - [0, 0, 0, 1]
      translation_m: [0.09990762134746835, -0.0010228715780792271, -0.11743472252291381]
      quaternion_xyzw: [-0.0011783542536772402, -0.08705864046714014, 0.0003711309800215161, 0.9962024226346079]
    diagnostics:
      captures_used: 15
      pairs_used: 105
      rotation_condition: 1.500709912277172
      rotation_residual_deg: 0.28135295826235235
      translation_residual_mm: 1.7009704721255197
      setup: "ChArUco: 15 captures of the 8 x 6 target"
      captures_unusable: 0
  opencv_park_charuco:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9848406534704592, -0.000537304801779822, -0.17346065425746104, 0.0998820663366423]
        - [0.0009466540012680776, 0.9999969591566438, 0.0022771744923449216, -0.0010201664609470347]
        - [0.17345890325399527, -0.002406861237522288, 0.9848381673660421, -0.11748227769573984]
        - [0, 0, 0, 1]
      translation_m: [0.0998820663366423, -0.0010201664609470347, -0.11748227769573984]
      quaternion_xyzw: [-0.0011754730722926053, -0.08706052251184333, 0.00037240399390032477, 0.996202261088724]
    diagnostics:
      captures_used: 15
      pairs_used: 105
      rotation_condition: .nan
      rotation_residual_deg: 0.28135308875665965
      translation_residual_mm: 1.7010914552780656
      setup: "ChArUco: 15 captures of the 8 x 6 target"
      captures_unusable: 0
  refined_charuco:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9850744544719586, -0.002955764633306923, -0.17210340671295735, 0.09949367966865065]
        - [0.0030526593099824114, 0.9999952961200107, 0.00029834374406363044, -1.531042084283744e-05]
        - [0.17210171532529916, -0.0008192638677105789, 0.9850788437423698, -0.11937441033096413]
        - [0, 0, 0, 1]
      translation_m: [0.09949367966865065, -1.531042084283744e-05, -0.11937441033096413]
      quaternion_xyzw: [-0.0002804503423107082, -0.08637418292765761, 0.0015077425510446353, 0.9962615864237588]
    diagnostics:
      captures_used: 14
      captures_rejected: 1
      rejected_captures: "[7]"
      corners_used: 486
      iterations: 6
      reprojection_rms_start_px: 0.14570718973148855
      reprojection_rms_px: 0.10018225062403374
      predicted_rotation_sd_deg: 0.011621928055269615
      predicted_translation_sd_mm: 0.07468378815229508
      rotation_residual_deg: 0.05327271531271188
      translation_residual_mm: 0.32295030374132716
      setup: "ChArUco: 15 captures of the 8 x 6 target"
      captures_unusable: 0
