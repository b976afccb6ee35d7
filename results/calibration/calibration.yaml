format: rigidcal-calibration
version: 1
meta:
  generator: "rigidcal calibrate"
  version: "0.1.0"
  source_revision: "8f7bcf4046a3"
  dataset: "../../../../tmp/tmp.LbLkrT3AEM/dataset"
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
        - [0.9845292021886556, -0.005943762976752998, -0.17511973537967288, 0.10007660687844788]
        - [0.0060940996907571455, 0.9999813793660519, 0.00032073373317490373, 0.00021572639450417094]
        - [0.17511456817389456, -0.0013829688516604148, 0.9845470915148885, -0.11916133798361267]
        - [0, 0, 0, 1]
      translation_m: [0.10007660687844788, 0.00021572639450417094, -0.11916133798361267]
      quaternion_xyzw: [-0.00042758265721222233, -0.08789921168945214, 0.0030211736205279804, 0.9961247001592717]
    diagnostics:
      captures_used: 1
      arm_method: "rigidcal"
      camera_method: "rigidcal"
  rigidcal_procrustes:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.984517805319137, -0.007421316665126523, -0.17512742523244243, 0.1000759252572789]
        - [0.007550711896191926, 0.9999714903368921, 7.254842427033541e-05, 0.00033848671159634634]
        - [0.17512189400371828, -0.0013937619484940594, 0.9845457732722136, -0.11916071854988888]
        - [0, 0, 0, 1]
      translation_m: [0.1000759252572789, 0.00033848671159634634, -0.11916071854988888]
      quaternion_xyzw: [-0.00036800476585227635, -0.08790323052303263, 0.0037575795461735405, 0.9961218636452372]
    diagnostics:
      captures_used: 1
      arm_method: "rigidcal_procrustes"
      camera_method: "rigidcal"
  tsai:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9872473800654336, 0.023290203866524778, -0.15748071932078628, 0.09628579123191665]
        - [-0.024880408494873822, 0.999657345713144, -0.008133660607585733, 0.001773112132572592]
        - [0.15723732326348205, 0.01194811975194817, 0.9874885653045952, -0.12200635049324679]
        - [0, 0, 0, 1]
      translation_m: [0.09628579123191665, 0.001773112132572592, -0.12200635049324679]
      quaternion_xyzw: [0.005036592292766853, -0.07893256669954866, -0.01208138574437187, 0.9967940222386936]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: 2.291872805574682
      rotation_residual_deg: 0.6214449712172888
      translation_residual_mm: 3.7191319302595267
  opencv_tsai:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.987247380065434, 0.023290203866524792, -0.15748071932078625, 0.09621751792359212]
        - [-0.02488040849487383, 0.9996573457131441, -0.008133660607585913, 0.001914122361452615]
        - [0.15723732326348208, 0.011948119751948351, 0.9874885653045955, -0.12232202821642395]
        - [0, 0, 0, 1]
      translation_m: [0.09621751792359212, 0.001914122361452615, -0.12232202821642395]
      quaternion_xyzw: [0.005036592292766944, -0.07893256669954866, -0.012081385744371875, 0.9967940222386937]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.6214449712172886
      translation_residual_mm: 3.719794799787455
  opencv_park:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9872427131529964, 0.023140990890556865, -0.1575319645878711, 0.09622005377785604]
        - [-0.024736240213855343, 0.9996606012340019, -0.00817317322545641, 0.001928749136472542]
        - [0.15728936310632557, 0.0119656542275762, 0.9874800653038587, -0.12231565218737663]
        - [0, 0, 0, 1]
      translation_m: [0.09622005377785604, 0.001928749136472542, -0.12231565218737663]
      quaternion_xyzw: [0.0050509062341388515, -0.07895856947972597, -0.012007819503025093, 0.9967927793291413]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.6214438983251481
      translation_residual_mm: 3.720166497278446
  opencv_horaud:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9872458373396032, 0.02316363781290107, -0.15750905541872337, 0.09621955032036521]
        - [-0.024756785660122623, 0.9996602006192765, -0.008159954755179829, 0.0019261356941062333]
        - [0.15726651970271507, 0.011955299289460496, 0.987483829031896, -0.12231799517304459]
        - [0, 0, 0, 1]
      translation_m: [0.09621955032036521, 0.0019261356941062333, -0.12231799517304459]
      quaternion_xyzw: [0.005044989802532366, -0.07894703010211537, -0.012018642529590779, 0.9967935928504426]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.6214436612733918
      translation_residual_mm: 3.7202131132479828
  opencv_andreff:
    usable: false
    reason: "OpenCV 4.6's solution does not fit the motions: RMS residual 0.623518 degrees and 29.2368 mm, against at most 1.87433 degrees and 11.2574 mm (3 times the project's Tsai-Lenz on the same captures)"
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.6235180151645515
      translation_residual_mm: 29.23677980398157
  opencv_daniilidis:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9872373692360759, 0.023627156010058197, -0.1574932832939499, 0.09579023794050123]
        - [-0.025231564140822057, 0.9996480407764629, -0.00819528784038979, 0.0017207091428530817]
        - [0.15724422073589722, 0.012064496286858772, 0.9874860520404857, -0.12280083559656227]
        - [0, 0, 0, 1]
      translation_m: [0.09579023794050123, 0.0017207091428530817, -0.12280083559656227]
      quaternion_xyzw: [0.005081250316785632, -0.07893766448898348, -0.012253999632231866, 0.9967912848301073]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.6214668195413591
      translation_residual_mm: 3.723526774046434
  opencv_shah:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9872457611590394, 0.023164833828045732, -0.15750935701483926, 0.09540792779372649]
        - [-0.02475790281215256, 0.9996601779543681, -0.008159341921104069, 0.0015760845713469807]
        - [0.1572668220631837, 0.011954877078435233, 0.9874837859895149, -0.12298175860408807]
        - [0, 0, 0, 1]
      translation_m: [0.09540792779372649, 0.0015760845713469807, -0.12298175860408807]
      quaternion_xyzw: [0.005044730298944003, -0.0789471829861799, -0.012019222896134297, 0.9967935750574091]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.6214436615198322
      translation_residual_mm: 3.7391493236730367
  opencv_li:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.98723112236082, 0.023117582846530593, -0.15760802138701316, 0.10021978555574611]
        - [-0.024702134769113704, 0.9996620236242242, -0.00810204056823527, 0.004329635899777698]
        - [0.1573674540050895, 0.011891841188587125, 0.9874685152110428, -0.12022205288895091]
        - [0, 0, 0, 1]
      translation_m: [0.10021978555574611, 0.004329635899777698, -0.12022205288895091]
      quaternion_xyzw: [0.005014566919311274, -0.07899744624410558, -0.011993427637651832, 0.9967900557785585]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.6214489891667335
      translation_residual_mm: 4.141255968042149
  rigidcal_colour_range:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9845292021886555, -0.00594376297675284, -0.1751197353796728, 0.10043328744952333]
        - [0.006094099690757033, 0.9999813793660518, 0.00032073373317517955, 0.00022483168975681415]
        - [0.17511456817389448, -0.001382968851660667, 0.9845470915148885, -0.12062401951150775]
        - [0, 0, 0, 1]
      translation_m: [0.10043328744952333, 0.00022483168975681415, -0.12062401951150775]
      quaternion_xyzw: [-0.0004275826572123548, -0.0878992116894521, 0.0030211736205279127, 0.9961247001592717]
    diagnostics:
      captures_used: 1
      arm_method: "rigidcal"
      camera_method: "rigidcal_colour_range"
  tsai_depth:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9849101468465585, -0.002634082219980163, -0.1730464222385084, 0.10061999305070601]
        - [0.0023901543427402505, 0.9999958346583783, -0.0016179703677878655, 0.0001508608212342881]
        - [0.17304996330802158, 0.0011799477749222932, 0.9849123402223877, -0.1190913364404807]
        - [0, 0, 0, 1]
      translation_m: [0.10061999305070601, 0.0001508608212342881, -0.1190913364404807]
      quaternion_xyzw: [0.0007021334973859948, -0.08685238567453335, 0.001260824873904437, 0.9962201465699392]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: 2.3042416152763234
      rotation_residual_deg: 0.26621448233545164
      translation_residual_mm: 0.19723227423287826
