format: rigidcal-calibration
version: 1
meta:
  generator: "rigidcal calibrate"
  version: "0.1.0"
  source_revision: "13efadfcda86-dirty"
  dataset: "/tmp/tmp.zRT7O0mPT3/dataset"
  arm_method: "rigidcal"
  camera_method: "rigidcal"
  dataset_provenance.generator: "rigidcal simulate"
  dataset_provenance.version: "0.1.0"
  dataset_provenance.source_revision: "13efadfcda86-dirty"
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
  dataset_provenance.predicted.camera_depth_plane_m: "0.00699031917913008"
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
      - [0.9858723594496082, 0.004534395318968487, -0.16743694375004034, 0.08148207771140614]
      - [0.003454755227812564, -0.999971326469445, -0.006738761403610768, 0.0003420561361792483]
      - [-0.16746269894988183, 0.00606510494799629, -0.9858597562343191, 0.3457868363331217]
      - [0, 0, 0, 1]
    translation_m: [0.08148207771140614, 0.0003420561361792483, 0.3457868363331217]
    quaternion_xyzw: [0.996456652613822, 0.002004389886359978, -0.08402263204862985, 0.003212349056534728]
  method: rigidcal
  by_method:
    rigidcal:
      usable: true
      reason: ""
      X_WC:
        matrix:
          - [0.9858723594496082, 0.004534395318968487, -0.16743694375004034, 0.08148207771140614]
          - [0.003454755227812564, -0.999971326469445, -0.006738761403610768, 0.0003420561361792483]
          - [-0.16746269894988183, 0.00606510494799629, -0.9858597562343191, 0.3457868363331217]
          - [0, 0, 0, 1]
        translation_m: [0.08148207771140614, 0.0003420561361792483, 0.3457868363331217]
        quaternion_xyzw: [0.996456652613822, 0.002004389886359978, -0.08402263204862985, 0.003212349056534728]
      diagnostics:
        dots_used: 8
        plane_rms_mm: 1.1009535939922996e-14
        singular_value_1_mm: 100.00000000000003
        singular_value_2_mm: 100.00000000000003
        singular_value_3_mm: 3.1139670083346244e-14
        layout_rms_mm: 4.221717528208247e-14
        layout_max_mm: 5.96906223549092e-14
        above_distance_mm: 30.000000000000018
        marker_pose_source: "images: marker aligned on the depth plane (method.md Step 2.2)"
        marker_found: true
        corner_reprojection_rms_px: 0.061040680059171744
        marker_side_px: 74.11634234258995
        viewing_angle_deg: 13.439849581196462
        depth_valid_fraction: 1
        plane_inliers: 60045
        plane_rms_mm: 0.4231525631057915
        expected_depth_rms_mm: 0.4260093396081045
        depth_correction_mm: 7.713346561027374
        depth_correction_deg: 0.2124203790338028
    rigidcal_colour_range:
      usable: true
      reason: ""
      X_WC:
        matrix:
          - [0.9858723594496082, 0.004534395318968522, -0.16743694375004034, 0.0832512149643878]
          - [0.0034547552278126003, -0.999971326469445, -0.006738761403610764, 0.00034948285221450635]
          - [-0.16746269894988183, 0.0060651049479962795, -0.9858597562343191, 0.3532945532560294]
          - [0, 0, 0, 1]
        translation_m: [0.0832512149643878, 0.00034948285221450635, 0.3532945532560294]
        quaternion_xyzw: [0.996456652613822, 0.002004389886359996, -0.08402263204862985, 0.003212349056534724]
      diagnostics:
        dots_used: 8
        plane_rms_mm: 1.0487805104793913e-14
        singular_value_1_mm: 100.00000000000003
        singular_value_2_mm: 100
        singular_value_3_mm: 2.9663992437450664e-14
        layout_rms_mm: 7.19810853515678e-14
        layout_max_mm: 1.1210126175528405e-13
        above_distance_mm: 30.000000000000018
        marker_pose_source: "images: orientation from the depth plane, range from the colour pose"
        marker_found: true
        corner_reprojection_rms_px: 0.061040680059171744
        marker_side_px: 74.11634234258995
        viewing_angle_deg: 13.439849581196462
        depth_valid_fraction: 1
        plane_inliers: 60045
        plane_rms_mm: 0.4231525631057915
        expected_depth_rms_mm: 0.4260093396081045
        depth_correction_mm: 5.594483210025203e-14
        depth_correction_deg: 0.2124203790338028
hand_eye:
  rigidcal:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9845351558380216, -0.0060547479264713155, -0.1750824575637168, 0.09858232541190429]
        - [0.006201637122955826, 0.9999807270733596, 0.00029185412549322803, 0.0001898786285841397]
        - [0.17507731610919489, -0.001373138515329929, 0.9845537303136985, -0.11313289841821256]
        - [0, 0, 0, 1]
      translation_m: [0.09858232541190429, 0.0001898786285841397, -0.11313289841821256]
      quaternion_xyzw: [-0.0004178668936117308, -0.08788037454636854, 0.003076012122781118, 0.9961261984840425]
    diagnostics:
      captures_used: 1
      arm_method: "rigidcal"
      camera_method: "rigidcal"
  rigidcal_procrustes:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9845236003451596, -0.00753230060381594, -0.17509010483467452, 0.09858163826044027]
        - [0.00765825760809611, 0.9999706741593066, 4.372400103414605e-05, 0.00031049575711382523]
        - [0.17508464082783395, -0.0013839324383721262, 0.9845524126613037, -0.11313228992548882]
        - [0, 0, 0, 1]
      translation_m: [0.09858163826044027, 0.00031049575711382523, -0.11313228992548882]
      quaternion_xyzw: [-0.0003583031358870223, -0.08788438591815316, 0.003812419075744852, 0.9961233215779272]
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
        - [0.9845351558380216, -0.006054747926471281, -0.1750824575637168, 0.10040917691555601]
        - [0.00620163712295579, 0.9999807270733596, 0.00029185412549322283, 0.00023678127146478743]
        - [0.17507731610919489, -0.0013731385153299184, 0.9845537303136985, -0.1206266377315467]
        - [0, 0, 0, 1]
      translation_m: [0.10040917691555601, 0.00023678127146478743, -0.1206266377315467]
      quaternion_xyzw: [-0.0004178668936117268, -0.08788037454636854, 0.0030760121227811008, 0.9961261984840425]
    diagnostics:
      captures_used: 1
      arm_method: "rigidcal"
      camera_method: "rigidcal_colour_range"
  tsai_depth:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9849076483098947, -0.0030272289796489187, -0.1730542116950004, 0.09878779389298954]
        - [0.002754263743665245, 0.9999945554417552, -0.001817448232234882, 0.00010916039077509682]
        - [0.17305877132322295, 0.0013133817233753227, 0.98491062370986, -0.11710745860330946]
        - [0, 0, 0, 1]
      translation_m: [0.09878779389298954, 0.00010916039077509682, -0.11710745860330946]
      quaternion_xyzw: [0.000785677777382129, -0.08685661089117054, 0.0014508582124253707, 0.9962194571806844]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: 2.30507451828964
      rotation_residual_deg: 0.276195883187348
      translation_residual_mm: 0.3553413905186993
