format: rigidcal-calibration
version: 1
meta:
  generator: "rigidcal calibrate"
  version: "0.1.0"
  source_revision: "13fbad925840"
  dataset: "/tmp/tmp.sESuiwv9Wd/dataset"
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
        - [0.9845486960956397, -0.006055129089137545, -0.1750062868244754, 0.0985550040966875]
        - [0.006205391947514665, 0.9999806978816662, 0.00031140788915347706, 0.00018301429539931656]
        - [0.1750010232174497, -0.0013925788342449919, 0.9845672666694929, -0.11313691244544571]
        - [0, 0, 0, 1]
      translation_m: [0.0985550040966875, 0.00018301429539931656, -0.11313691244544571]
      quaternion_xyzw: [-0.00042765186782315695, -0.08784181111027696, 0.003077039656360821, 0.9961295925539506]
    diagnostics:
      captures_used: 1
      arm_method: "rigidcal"
      camera_method: "rigidcal"
  rigidcal_procrustes:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9845371356138541, -0.0075326815766757725, -0.17501396317302986, 0.09855432714797421]
        - [0.007662031616415514, 0.9999706441956981, 6.339043844036819e-05, 0.0003035910183964074]
        - [0.17500834799738932, -0.001403372759833324, 0.9845659493787712, -0.11313630408405381]
        - [0, 0, 0, 1]
      translation_m: [0.09855432714797421, 0.0003035910183964074, -0.11313630408405381]
      quaternion_xyzw: [-0.000368116620158854, -0.08784582972895306, 0.003813448872665403, 0.9961267149801178]
    diagnostics:
      captures_used: 1
      arm_method: "rigidcal_procrustes"
      camera_method: "rigidcal"
  tsai:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9876034176899041, 0.023194706284620628, -0.1552465618543362, 0.09544202631012627]
        - [-0.02549017328392969, 0.9995929774624954, -0.012811341601053312, 0.0029845648068975335]
        - [0.15488621769924293, 0.016609786513794432, 0.9877926779232521, -0.11929090612888221]
        - [0, 0, 0, 1]
      translation_m: [0.09544202631012627, 0.0029845648068975335, -0.11929090612888221]
      quaternion_xyzw: [0.007378385733963183, -0.07777673471119104, -0.012209450958715092, 0.9968687317139168]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: 2.3009250203036613
      rotation_residual_deg: 0.5369181658269828
      translation_residual_mm: 3.0867068479649644
  opencv_tsai:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9876034176899036, 0.02319470628462057, -0.1552465618543362, 0.09539336831886254]
        - [-0.025490173283929708, 0.9995929774624952, -0.012811341601053147, 0.0031352171070654113]
        - [0.15488621769924296, 0.01660978651379427, 0.9877926779232518, -0.11947922903262805]
        - [0, 0, 0, 1]
      translation_m: [0.09539336831886254, 0.0031352171070654113, -0.11947922903262805]
      quaternion_xyzw: [0.007378385733963102, -0.07777673471119106, -0.012209450958715085, 0.9968687317139165]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.5369181658269836
      translation_residual_mm: 3.0873024167149725
  opencv_park:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9875998752635597, 0.02306749928390689, -0.15528804479478892, 0.09539480853112635]
        - [-0.025370763880643965, 0.999595308067386, -0.012866407027414706, 0.0031478546558116813]
        - [0.15492840514093625, 0.016646638293340593, 0.9877854416390311, -0.11947410561679593]
        - [0, 0, 0, 1]
      translation_m: [0.09539480853112635, 0.0031478546558116813, -0.11947410561679593]
      quaternion_xyzw: [0.007401445081021096, -0.07779780068354665, -0.0121476161045415, 0.9968676723830973]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.536917363978983
      translation_residual_mm: 3.087600083477247
  opencv_horaud:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9876022968024925, 0.02308471469613749, -0.15527008500622233, 0.09539477289157099]
        - [-0.025383972749976894, 0.9995952932704563, -0.012841479625768176, 0.003145656714945211]
        - [0.15491080426448636, 0.016623646379435607, 0.9877885892756514, -0.11947586630573115]
        - [0, 0, 0, 1]
      translation_m: [0.09539477289157099, 0.003145656714945211, -0.11947586630573115]
      quaternion_xyzw: [0.007389422446728567, -0.07778882823438144, -0.012155237582032926, 0.9968683688617821]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.5369169966509666
      translation_residual_mm: 3.0877262963348047
  opencv_andreff:
    usable: false
    reason: "OpenCV 4.6's solution does not fit the motions: RMS residual 0.538248 degrees and 25.6426 mm, against at most 1.62075 degrees and 9.36012 mm (3 times the project's Tsai-Lenz on the same captures)"
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.5382478277498044
      translation_residual_mm: 25.642634292555847
  opencv_daniilidis:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9875983121269553, 0.023544110931174055, -0.1552264433801461, 0.09500816855689852]
        - [-0.02585069437842885, 0.999583127738763, -0.012857384654153661, 0.0029675082130750136]
        - [0.15485901809110827, 0.016710642730079817, 0.9877952414014787, -0.12031934259434436]
        - [0, 0, 0, 1]
      translation_m: [0.09500816855689852, 0.0029675082130750136, -0.12031934259434436]
      quaternion_xyzw: [0.007415237466082761, -0.07776498924697599, -0.012387509190313423, 0.9968671778711541]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.5369404268475613
      translation_residual_mm: 3.0928424719099143
  opencv_shah:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9876022301728477, 0.023085560962571562, -0.15527038298613632, 0.09468179508458308]
        - [-0.025384755843001705, 0.9995952798165348, -0.012840978907203038, 0.0028989053685529896]
        - [0.15491110072686587, 0.016623280168108684, 0.9877885489455948, -0.12091043600876904]
        - [0, 0, 0, 1]
      translation_m: [0.09468179508458308, 0.0028989053685529896, -0.12091043600876904]
      quaternion_xyzw: [0.007389205145317201, -0.07778897849003491, -0.01215564638565776, 0.9968683537627947]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.5369169968388201
      translation_residual_mm: 3.1129224101567035
  opencv_li:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9875932906035938, 0.023055939518317192, -0.15533163234735514, 0.09884305578561464]
        - [-0.025350144798985508, 0.9995966220092913, -0.012804820431550595, 0.0052932289829761454]
        - [0.15497374782019263, 0.016583634117451444, 0.9877793886116585, -0.11851862004733836]
        - [0, 0, 0, 1]
      translation_m: [0.09884305578561464, 0.0052932289829761454, -0.11851862004733836]
      quaternion_xyzw: [0.007370210014707205, -0.07782021394541308, -0.012139563406210504, 0.9968662524662654]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.5369194049811317
      translation_residual_mm: 3.462618843636271
  rigidcal_colour_range:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9845486960956397, -0.006055129089137536, -0.17500628682447542, 0.10038189419919237]
        - [0.0062053919475146555, 0.9999806978816662, 0.0003114078891534762, 0.0002297840745426479]
        - [0.17500102321744973, -0.0013925788342449901, 0.9845672666694929, -0.1206333314195906]
        - [0, 0, 0, 1]
      translation_m: [0.10038189419919237, 0.0002297840745426479, -0.1206333314195906]
      quaternion_xyzw: [-0.0004276518678231563, -0.08784181111027697, 0.0030770396563608166, 0.9961295925539506]
    diagnostics:
      captures_used: 1
      arm_method: "rigidcal"
      camera_method: "rigidcal_colour_range"
  tsai_depth:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9849237537828134, -0.0027842542860516423, -0.17296660707328024, 0.09876778234638756]
        - [0.0025004405775334825, 0.9999951464563352, -0.0018587255555087543, 9.747289640806359e-05]
        - [0.17297094273689478, 0.0013982102284994069, 0.9849259352747631, -0.11694656570133445]
        - [0, 0, 0, 1]
      translation_m: [0.09876778234638756, 9.747289640806359e-05, -0.11694656570133445]
      quaternion_xyzw: [0.0008173205789397692, -0.08681223617491778, 0.001326182077839394, 0.9962234733625172]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: 2.3055581249140102
      rotation_residual_deg: 0.27589379243952955
      translation_residual_mm: 0.3488776587658381
