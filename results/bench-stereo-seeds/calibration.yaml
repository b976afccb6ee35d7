format: rigidcal-calibration
version: 1
meta:
  generator: "rigidcal calibrate"
  version: "0.1.0"
  source_revision: "e8e1e5046477"
  dataset: "/tmp/rigidcal-bench-2423/seed-1"
  arm_method: "rigidcal"
  camera_method: "stereo_aruco"
  dataset_provenance.generator: "rigidcal simulate"
  dataset_provenance.version: "0.1.0"
  dataset_provenance.source_revision: "e8e1e5046477"
  dataset_provenance.seed: "1"
  dataset_provenance.config.cell.board.aruco_dictionary: "DICT_4X4_50"
  dataset_provenance.config.cell.board.marker_id: "0"
  dataset_provenance.config.cell.board.marker_size_m: "0.015"
  dataset_provenance.config.cell.board.dot_radius_m: "0.035"
  dataset_provenance.config.cell.board.above_height_m: "0.02"
  dataset_provenance.config.cell.board.dot_angles_deg: "[0, 45, 90, 135, 180, 225, 270, 315]"
  dataset_provenance.config.cell.board_size_m: "0.15"
  dataset_provenance.config.cell.dot_diameter_m: "0.003"
  dataset_provenance.config.cell.ring_outer_diameter_m: "0.015"
  dataset_provenance.config.cell.ring_tube_diameter_m: "0.003"
  dataset_provenance.config.cell.psm1_marker_diameter_m: "0.006"
  dataset_provenance.config.cell.ring_locations_m: "[[-0.035, 0.035], [0, 0.035], [0.035, 0.035], [-0.035, 0], [0, 0], [0.035, 0], [-0.035, -0.035], [0, -0.035], [0.035, -0.035]]"
  dataset_provenance.config.cell.arms.ECM: "{rcm_m: [0, 0, 0.22], vertical: true, yaw_deg: 0}"
  dataset_provenance.config.cell.arms.PSM1: "{rcm_m: [0, -0.1, 0.09], vertical: false, yaw_deg: 0}"
  dataset_provenance.config.cell.arms.PSM2: "{rcm_m: [0, 0.1, 0.09], vertical: false, yaw_deg: 0}"
  dataset_provenance.config.cell.camera_mount: "{p_KC_m: [-0.00215, 0, 0], rpy_KC_deg: [0, -0, 0]}"
  dataset_provenance.config.cell.adapter: "{p_KA_m: [0, 0, 0.03]}"
  dataset_provenance.config.cell.charuco.aruco_dictionary: "DICT_5X5_100"
  dataset_provenance.config.cell.charuco.squares_x: "8"
  dataset_provenance.config.cell.charuco.squares_y: "6"
  dataset_provenance.config.cell.charuco.square_length_m: "0.008"
  dataset_provenance.config.cell.charuco.marker_length_m: "0.0059"
  dataset_provenance.config.cell.charuco.p_WT_m: "[-0.032, 0.024, 0.003]"
  dataset_provenance.config.cell.charuco.yaw_deg: "0"
  dataset_provenance.config.camera: "{width_px: 1280, height_px: 1024, fovy_deg: 52.641915, model: stereo_endoscope, baseline_m: 0.0043}"
  dataset_provenance.config.noise.kinematic_error_mean_mm: "1.02"
  dataset_provenance.config.noise.joint_noise_rad: "7.7e-06"
  dataset_provenance.config.noise.joint_noise_m: "1.3e-06"
  dataset_provenance.config.noise.base_position_jitter_mm: "10"
  dataset_provenance.config.noise.base_rotation_jitter_deg: "1"
  dataset_provenance.config.noise.touch_placement_mm: "0.25"
  dataset_provenance.config.noise.adapter_tolerance_mm: "0.1"
  dataset_provenance.config.noise.hysteresis_touch_mm: "0.3"
  dataset_provenance.config.noise.hysteresis_reach_mm: "0.5"
  dataset_provenance.config.noise.servo_repeatability_mm: "0.1"
  dataset_provenance.config.noise.touch_bias_mm: "0.3"
  dataset_provenance.config.noise.board_print_scale: "0.001"
  dataset_provenance.config.noise.depth_subpixel: "0.08"
  dataset_provenance.config.noise.depth_focal_px: "640"
  dataset_provenance.config.noise.depth_baseline_m: "0.05"
  dataset_provenance.config.noise.depth_scale_bias: "-0.002"
  dataset_provenance.config.noise.depth_quantisation_mm: "1"
  dataset_provenance.config.noise.disparity_search_px: "126"
  dataset_provenance.config.noise.grazing_margin_deg: "5"
  dataset_provenance.config.noise.depth_edge_jump_mm: "10"
  dataset_provenance.config.noise.color_noise_sigma: "2"
  dataset_provenance.config.noise.depth_ripple_mm: "0"
  dataset_provenance.config.noise.depth_ripple_length_px: "200"
  dataset_provenance.config.noise.depth_edge_window_px: "0"
  dataset_provenance.config.noise.depth_drift_mm: "0"
  dataset_provenance.config.noise.color_depth_extrinsic_mm: "0"
  dataset_provenance.config.noise.color_depth_extrinsic_deg: "0"
  dataset_provenance.config.noise.intrinsics_focal_px: "0"
  dataset_provenance.config.noise.intrinsics_principal_px: "0"
  dataset_provenance.config.noise.intrinsics_k1: "0"
  dataset_provenance.config.noise.stereo_epipolar_px: "0.1"
  dataset_provenance.config.noise.lens_blur_px: "0"
  dataset_provenance.config.noise.image_warp_px: "0.1"
  dataset_provenance.config.procedure.ecm_calibration_jp: "[0, 0, 0.1, 0]"
  dataset_provenance.config.procedure.ecm_further_jp: "[[0.12, 0, 0.1, 0.2], [0, 0.12, 0.1, -0.2], [-0.1, -0.08, 0.12, 0.3], [0.08, -0.12, 0.1, -0.3]]"
  dataset_provenance.config.procedure.charuco_captures: "15"
  dataset_provenance.config.procedure.park_jp.PSM1: "[0, 0, 0, 0, 0, 0]"
  dataset_provenance.config.procedure.park_jp.PSM2: "[0, 0, 0, 0, 0, 0]"
  dataset_provenance.predicted.touch_fle_m: "0.0003535533905932738"
  dataset_provenance.predicted.touch_systematic_m: "0.0011067"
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
        - [0.013494553527084735, 0.9999077318357583, -0.001557189832089509, 0.008651042983915842]
        - [-0.6560335839447189, 0.007678389081460513, -0.7546926388124912, -0.10997125176788745]
        - [-0.7546110479987368, 0.011205809037379943, 0.656076669362709, 0.08512384592754807]
        - [0, 0, 0, 1]
      translation_m: [0.008651042983915842, -0.10997125176788745, 0.08512384592754807]
      quaternion_xyzw: [0.2956938852440625, 0.2907349162861534, -0.6393167694410501, 0.6475433599326099]
    method: rigidcal
    by_method:
      rigidcal:
        usable: true
        reason: ""
        X_WB:
          matrix:
            - [0.013494553527084735, 0.9999077318357583, -0.001557189832089509, 0.008651042983915842]
            - [-0.6560335839447189, 0.007678389081460513, -0.7546926388124912, -0.10997125176788745]
            - [-0.7546110479987368, 0.011205809037379943, 0.656076669362709, 0.08512384592754807]
            - [0, 0, 0, 1]
          translation_m: [0.008651042983915842, -0.10997125176788745, 0.08512384592754807]
          quaternion_xyzw: [0.2956938852440625, 0.2907349162861534, -0.6393167694410501, 0.6475433599326099]
        diagnostics:
          dots_used: 8
          plane_rms_mm: 0.08614292770961712
          singular_value_1_mm: 70.3251195127263
          singular_value_2_mm: 69.92585743979558
          singular_value_3_mm: 0.24364899333893128
          layout_rms_mm: 0.4187189224629172
          layout_max_mm: 0.6928632386156238
          above_distance_mm: 19.74036289980473
          fle_estimate_mm: 0.48179803538103466
          predicted_tre_centre_mm: 0.1703413289901429
          predicted_tre_dot_1_mm: 0.3406826579802858
      rigidcal_procrustes:
        usable: true
        reason: ""
        X_WB:
          matrix:
            - [0.014153514476866816, 0.9998995105091392, -0.0008043081102993158, 0.008760781567848057]
            - [-0.6560145599902765, 0.008678773706210023, -0.7546983344143011, -0.10996312669821257]
            - [-0.7546155147548431, 0.011209271632874704, 0.6560714725704383, 0.08512311894353905]
            - [0, 0, 0, 1]
          translation_m: [0.008760781567848057, -0.10996312669821257, 0.08512311894353905]
          quaternion_xyzw: [0.29555171637135624, 0.29088390581935986, -0.6389912331924752, 0.6478625936017443]
        diagnostics:
          dots_used: 8
          plane_rms_mm: 0.08614292770961712
          singular_value_1_mm: 70.3251195127263
          singular_value_2_mm: 69.92585743979558
          singular_value_3_mm: 0.24364899333893128
          layout_rms_mm: 0.4172493381334098
          layout_max_mm: 0.6937314749841831
          above_distance_mm: 19.74036289980473
          fle_estimate_mm: 0.48179803538103466
          predicted_tre_centre_mm: 0.1703413289901429
          predicted_tre_dot_1_mm: 0.24089901769051733
  PSM2:
    X_WB:
      matrix:
        - [0.0028180008806147853, -0.9999367144182711, -0.010891557713694027, 0.0007787534993939987]
        - [0.6625255327145569, -0.006291317941562392, 0.7490129089807803, 0.1081550182682759]
        - [-0.7490340295155687, -0.009326654113456158, 0.6624658754613093, 0.09280253644394777]
        - [0, 0, 0, 1]
      translation_m: [0.0007787534993939987, 0.1081550182682759, 0.09280253644394777]
      quaternion_xyzw: [-0.2943821680065167, 0.286541797001988, 0.6453563342298302, 0.6440094250863806]
    method: rigidcal
    by_method:
      rigidcal:
        usable: true
        reason: ""
        X_WB:
          matrix:
            - [0.0028180008806147853, -0.9999367144182711, -0.010891557713694027, 0.0007787534993939987]
            - [0.6625255327145569, -0.006291317941562392, 0.7490129089807803, 0.1081550182682759]
            - [-0.7490340295155687, -0.009326654113456158, 0.6624658754613093, 0.09280253644394777]
            - [0, 0, 0, 1]
          translation_m: [0.0007787534993939987, 0.1081550182682759, 0.09280253644394777]
          quaternion_xyzw: [-0.2943821680065167, 0.286541797001988, 0.6453563342298302, 0.6440094250863806]
        diagnostics:
          dots_used: 8
          plane_rms_mm: 0.1253778879343095
          singular_value_1_mm: 70.21119130861577
          singular_value_2_mm: 69.91365277801792
          singular_value_3_mm: 0.35462221907678915
          layout_rms_mm: 0.5530787834133987
          layout_max_mm: 1.0707751977923665
          above_distance_mm: 19.69682475987241
          fle_estimate_mm: 0.4810480806685123
          predicted_tre_centre_mm: 0.17007617995873917
          predicted_tre_dot_1_mm: 0.3401523599174784
      rigidcal_procrustes:
        usable: true
        reason: ""
        X_WB:
          matrix:
            - [-0.004055408835159008, -0.9998172600301389, -0.018681547179133146, -0.00034618448068201874]
            - [0.6624748276313129, -0.016680235942241856, 0.7488984393652945, 0.1081627508072449]
            - [-0.7490731983017693, -0.009338965399743663, 0.66242141217749, 0.09279614592303571]
            - [0, 0, 0, 1]
          translation_m: [-0.00034618448068201874, 0.1081627508072449, 0.09279614592303571]
          quaternion_xyzw: [-0.29588993516576095, 0.28502357828582664, 0.6486827146137957, 0.6406414300137185]
        diagnostics:
          dots_used: 8
          plane_rms_mm: 0.1253778879343095
          singular_value_1_mm: 70.21119130861577
          singular_value_2_mm: 69.91365277801792
          singular_value_3_mm: 0.35462221907678915
          layout_rms_mm: 0.41659985830067753
          layout_max_mm: 0.8057469341879931
          above_distance_mm: 19.69682475987241
          fle_estimate_mm: 0.4810480806685123
          predicted_tre_centre_mm: 0.1700761799587392
          predicted_tre_dot_1_mm: 0.24052404033425615
  ECM:
    X_WB:
      matrix:
        - [0.9999859396637327, -0.004746966874054946, -0.002363637099522518, 0.016965792356912604]
        - [0.0047760210807466655, 0.9999111877632841, 0.012442114308049632, 0.002574265376774958]
        - [0.0023043648751614083, -0.012453228148353139, 0.9999198002896069, 0.21367755000994912]
        - [0, 0, 0, 1]
      translation_m: [0.016965792356912604, 0.002574265376774958, 0.21367755000994912]
      quaternion_xyzw: [-0.006223978045464472, -0.001167027200268352, 0.0023808014716690156, 0.9999771157027324]
    method: rigidcal
    by_method:
      rigidcal:
        usable: true
        reason: ""
        X_WB:
          matrix:
            - [0.9999859396637327, -0.004746966874054946, -0.002363637099522518, 0.016965792356912604]
            - [0.0047760210807466655, 0.9999111877632841, 0.012442114308049632, 0.002574265376774958]
            - [0.0023043648751614083, -0.012453228148353139, 0.9999198002896069, 0.21367755000994912]
            - [0, 0, 0, 1]
          translation_m: [0.016965792356912604, 0.002574265376774958, 0.21367755000994912]
          quaternion_xyzw: [-0.006223978045464472, -0.001167027200268352, 0.0023808014716690156, 0.9999771157027324]
        diagnostics:
          dots_used: 8
          plane_rms_mm: 0.11134378936149991
          singular_value_1_mm: 69.95527303630621
          singular_value_2_mm: 68.97024460764257
          singular_value_3_mm: 0.31492779400209264
          layout_rms_mm: 0.7657246312367656
          layout_max_mm: 1.2845119906642875
          above_distance_mm: 19.639863075953603
          fle_estimate_mm: 0.6893886328886603
          predicted_tre_centre_mm: 0.24373568859424755
          predicted_tre_dot_1_mm: 0.4874713771884951
      rigidcal_procrustes:
        usable: true
        reason: ""
        X_WB:
          matrix:
            - [0.9998257141857219, -0.01849770804752343, -0.002525084156955755, 0.01693080253724071]
            - [0.018527678265720715, 0.9997513022804291, 0.012412039585343614, 0.00280811136450588]
            - [0.0022948618897602057, -0.012456660289771574, 0.9999197793939931, 0.21367738010091686]
            - [0, 0, 0, 1]
          translation_m: [0.01693080253724071, 0.00280811136450588, 0.21367738010091686]
          quaternion_xyzw: [-0.006217566069202626, -0.0012050623131061324, 0.009256928862240324, 0.9999370975041559]
        diagnostics:
          dots_used: 8
          plane_rms_mm: 0.11134378936149991
          singular_value_1_mm: 69.95527303630621
          singular_value_2_mm: 68.97024460764257
          singular_value_3_mm: 0.31492779400209264
          layout_rms_mm: 0.5970280691618041
          layout_max_mm: 1.0450158157674414
          above_distance_mm: 19.639863075953603
          fle_estimate_mm: 0.6893886328886603
          predicted_tre_centre_mm: 0.24373568859424755
          predicted_tre_dot_1_mm: 0.34469431644433013
camera:
  X_WC:
    matrix:
      - [0.9999635458472901, 0.007571715624754692, -0.003946656687970541, 0.014906401295711292]
      - [0.007607318913165865, -0.9999297881660726, 0.009085562013813742, -0.0007858796862147351]
      - [-0.0038775862941069247, -0.009115254283414803, -0.9999509370283526, 0.11268096023362896]
      - [0, 0, 0, 1]
    translation_m: [0.014906401295711292, -0.0007858796862147351, 0.11268096023362896]
    quaternion_xyzw: [-0.9999805336907458, -0.003794832505863266, 0.0019560988235439976, 0.004550292651711091]
  method: stereo_aruco
  by_method:
    stereo_aruco:
      usable: true
      reason: ""
      X_WC:
        matrix:
          - [0.9999635458472901, 0.007571715624754692, -0.003946656687970541, 0.014906401295711292]
          - [0.007607318913165865, -0.9999297881660726, 0.009085562013813742, -0.0007858796862147351]
          - [-0.0038775862941069247, -0.009115254283414803, -0.9999509370283526, 0.11268096023362896]
          - [0, 0, 0, 1]
        translation_m: [0.014906401295711292, -0.0007858796862147351, 0.11268096023362896]
        quaternion_xyzw: [-0.9999805336907458, -0.003794832505863266, 0.0019560988235439976, 0.004550292651711091]
      diagnostics:
        dots_used: 8
        plane_rms_mm: 3.3788843672086435e-15
        singular_value_1_mm: 70
        singular_value_2_mm: 69.99999999999999
        singular_value_3_mm: 9.556928195593794e-15
        layout_rms_mm: 1.3718647064364317e-14
        layout_max_mm: 1.581490436034989e-14
        above_distance_mm: 20.000000000000007
        marker_pose_source: "images: the marker's corners triangulated from the rectified stereo pair, the plane fitted to them"
        marker_found_left: true
        marker_found_right: true
        corner_reprojection_rms_px: 0.008877343245917223
        corner_refinement: "edge_fit"
        edge_fit_shift_left_px: 0.25048935654646004
        edge_fit_shift_right_px: 0.38359409341698253
        marker_side_px: 137.8600809345331
        viewing_angle_deg: 7.546164616279491
        stereo_depth_mm: 112.74140237786362
        stereo_min_disparity_px: 39.39213835473822
        stereo_epipolar_rms_px: 0.16304255390456496
        stereo_corner_sigma_from_rows_px: 0.11528849548789108
        stereo_plane_rms_mm: 0.19877248580302573
        stereo_side_rms_mm: 0.04249146836005752
        stereo_depth_sigma_per_px_mm: 2.855999053095076
        predicted_corner_sigma_px: 0.1
        predicted_centre_mm: 0.20509104263686675
        predicted_rotation_deg: 2.181098681476577
        predicted_dots_mm: 0.9488968800842993
    stereo_sgbm:
      usable: true
      reason: ""
      X_WC:
        matrix:
          - [0.9998857871538316, 0.010348972550028682, -0.011014146127666267, 0.01558890716058685]
          - [0.010152011732427758, -0.9997901923893846, -0.01779066777223638, 0.0022700113293144244]
          - [-0.011195950408405805, 0.01767682010872413, -0.9997810663966868, 0.11180335505969724]
          - [0, 0, 0, 1]
        translation_m: [0.01558890716058685, 0.0022700113293144244, 0.11180335505969724]
        quaternion_xyzw: [0.9999321284392135, 0.005125593952675635, -0.005552901018077008, 0.00886747381952849]
      diagnostics:
        dots_used: 8
        plane_rms_mm: 1.4123060029547709e-14
        singular_value_1_mm: 69.99999999999999
        singular_value_2_mm: 69.99999999999999
        singular_value_3_mm: 3.994604607199147e-14
        layout_rms_mm: 2.3033048812038208e-14
        layout_max_mm: 2.881939084222627e-14
        above_distance_mm: 20.000000000000018
        marker_pose_source: "images: marker aligned on the depth plane of the rectified pair's dense matching (StereoSGBM)"
        marker_found: true
        corner_reprojection_rms_px: 0.06513029000399205
        marker_side_px: 137.46373226088176
        viewing_angle_deg: 7.599719809249642
        depth_valid_fraction: 0.5446963251704496
        depth_plane_inliers: 227521
        depth_plane_rms_mm: 2.7435544830300156
        expected_depth_rms_mm: 2.833304105676212
        depth_correction_mm: 0.7538419324593026
        depth_correction_deg: 0.8280935171515724
    stereo_left:
      usable: true
      reason: ""
      X_WC:
        matrix:
          - [0.9999576754379562, 0.00920005304680928, -7.972863408334499e-05, 0.014449664046830627]
          - [0.00920006441250955, -0.9999576682324681, 0.00014338023254291675, 0.00024120586564727172]
          - [-7.840615328408263e-05, -0.00014410767260645679, -0.9999999865427268, 0.11259488246691136]
          - [0, 0, 0, 1]
        translation_m: [0.014449664046830627, 0.00024120586564727172, 0.11259488246691136]
        quaternion_xyzw: [-0.9999894162206358, -0.004600078051040858, 3.9534115262210195e-05, 7.18727369725338e-05]
      diagnostics:
        dots_used: 8
        plane_rms_mm: 4.633083198232492e-15
        singular_value_1_mm: 70.00000000000003
        singular_value_2_mm: 70.00000000000003
        singular_value_3_mm: 1.310433818908661e-14
        layout_rms_mm: 1.0247336352858544e-14
        layout_max_mm: 1.5899003276961254e-14
        above_distance_mm: 19.999999999999996
        marker_pose_source: "images: the left eye's marker pose alone (IPPE refined on its corners' reprojection error)"
        marker_found: true
        corner_reprojection_rms_px: 0.008877343245917223
        marker_side_px: 137.8600809345331
        viewing_angle_deg: 7.313987750581618
        ambiguity_ratio: 74.377026171109
        mirror_tilt_chance: 1.1029802320224565e-87
        corner_refinement: "edge_fit"
        edge_fit_residual_rms: 7.9327107735139375
        edge_fit_shift_px: 0.25048935654646004
        predicted_corner_sigma_px: 0.1
        predicted_centre_mm: 0.0750542631769186
        predicted_rotation_deg: 0.5233698471223224
        predicted_dots_mm: 0.23452074702252906
    stereo_joint:
      usable: true
      reason: ""
      X_WC:
        matrix:
          - [0.999954473250382, 0.009530831338491539, 0.0004633363233554349, 0.014385819175129483]
          - [0.009531666683707314, -0.9999528881821734, -0.0018354144929146922, 0.0004780337712082633]
          - [0.0004458214687707835, 0.001839747299855306, -0.9999982082849402, 0.11260542793823326]
          - [0, 0, 0, 1]
        translation_m: [0.014385819175129483, 0.0004780337712082633, 0.11260542793823326]
        quaternion_xyzw: [0.9999881961450214, 0.004765680758954265, 0.00022729213095490613, 0.0009188012935897231]
      diagnostics:
        dots_used: 8
        plane_rms_mm: 1.6612012264366053e-15
        singular_value_1_mm: 69.99999999999999
        singular_value_2_mm: 69.99999999999997
        singular_value_3_mm: 4.698586608514932e-15
        layout_rms_mm: 1.2731902327861694e-14
        layout_max_mm: 2.0816681711721685e-14
        above_distance_mm: 20.000000000000007
        marker_pose_source: "images: the marker's pose fitted to both eyes' corners at once (Levenberg-Marquardt on their 16 reprojection errors, from the left eye's pose and the triangulated one)"
        marker_found_left: true
        marker_found_right: true
        stereo_reprojection_rms_px: 0.07546264580275983
        stereo_reprojection_left_rms_px: 0.05993084908518935
        stereo_reprojection_right_rms_px: 0.0883035398556243
        stereo_epipolar_rms_px: 0.16304255390456496
        viewing_angle_deg: 7.284316227525093
        fit_iterations: 5
        fit_start: "left eye's pose"
        predicted_corner_sigma_px: 0.1
        predicted_centre_mm: 0.05209650087373289
        predicted_rotation_deg: 0.3316600402000227
        predicted_dots_mm: 0.1501538061096648
hand_eye:
  rigidcal:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9999769583671632, 0.002763916032411898, -0.006200282487359304, -0.0023074655491773666]
        - [-0.002896967569523024, 0.9997634968032197, -0.02155360848441976, 0.002092570922976246]
        - [0.006139243736683685, 0.02157107387137451, 0.9997484675949132, 0.0003283610823800881]
        - [0, 0, 0, 1]
      translation_m: [-0.0023074655491773666, 0.002092570922976246, 0.0003283610823800881]
      quaternion_xyzw: [0.010781859406312993, -0.0030850786514898926, -0.001415311320046496, 0.9999361133049071]
    diagnostics:
      captures_used: 1
      arm_method: "rigidcal"
      camera_method: "stereo_aruco"
  rigidcal_procrustes:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.999921236547016, -0.010987901759807954, -0.006065205454336893, -0.002321734160818439]
        - [0.010854475118208938, 0.9997075544898507, -0.02160985575682434, 0.0022978059222331926]
        - [0.0063008786843332405, 0.02154231906827552, 0.9997480819771376, 0.0003307459683322689]
        - [0, 0, 0, 1]
      translation_m: [-0.002321734160818439, 0.0022978059222331926, 0.0003307459683322689]
      quaternion_xyzw: [0.01078888409460905, -0.0030917618640785784, 0.0054610195996569345, 0.9999221060930201]
    diagnostics:
      captures_used: 1
      arm_method: "rigidcal_procrustes"
      camera_method: "stereo_aruco"
  tsai:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9997654687434021, 0.01640149220128323, 0.014142084777602109, -0.00294960581948854]
        - [-0.016353126710381416, 0.999860051402361, -0.0035288605047109492, 0.00013049897676707797]
        - [-0.014197984190717225, 0.003296765572305339, 0.999893768648291, -0.0045133948133639894]
        - [0, 0, 0, 1]
      translation_m: [-0.00294960581948854, 0.00013049897676707797, -0.0045133948133639894]
      quaternion_xyzw: [0.0017065090645888826, 0.0070854430113540525, -0.008189146819531638, 0.9999399092938103]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: 2.32803505250254
      rotation_residual_deg: 0.7447547473028164
      translation_residual_mm: 1.1188860059902954
  opencv_tsai:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9997654687434019, 0.01640149220128336, 0.014142084777602171, -0.003103738094382635]
        - [-0.016353126710381347, 0.9998600514023612, -0.003528860504710947, -9.563987541430085e-05]
        - [-0.014197984190717291, 0.0032967655723053347, 0.9998937686482907, -0.004143779666230014]
        - [0, 0, 0, 1]
      translation_m: [-0.003103738094382635, -9.563987541430085e-05, -0.004143779666230014]
      quaternion_xyzw: [0.0017065090645888808, 0.007085443011354085, -0.008189146819531654, 0.9999399092938103]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.7447547473028162
      translation_residual_mm: 1.1245226794688783
  opencv_park:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9997650842055145, 0.016414103226098653, 0.014154632415708024, -0.0031033820663851296]
        - [-0.01636574920214691, 0.9998598576953135, -0.0035252265977947506, -9.571299017412647e-05]
        - [-0.01421051218617106, 0.0032927473022238696, 0.9998936039192423, -0.004144281223499708]
        - [0, 0, 0, 1]
      translation_m: [-0.0031033820663851296, -9.571299017412647e-05, -0.004144281223499708]
      quaternion_xyzw: [0.0017045960637042282, 0.00709171295516873, -0.008195456338992478, 0.9999398164164769]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.7447547555090458
      translation_residual_mm: 1.1246406713149637
  opencv_horaud:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9997651045781292, 0.016419371449663114, 0.014147081291930744, -0.003103472515697737]
        - [-0.01637097087822069, 0.9998597543499563, -0.0035302894710528133, -9.561748313313473e-05]
        - [-0.014203062359468789, 0.003297858766376165, 0.9998936929229877, -0.004143987385484925]
        - [0, 0, 0, 1]
      translation_m: [-0.003103472515697737, -9.561748313313473e-05, -0.004143987385484925]
      quaternion_xyzw: [0.001707139799860927, 0.007087962486488435, -0.008198078965560402, 0.9999398171703977]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.7447547245136944
      translation_residual_mm: 1.1247416575178322
  opencv_andreff:
    usable: false
    reason: "OpenCV 4.6's solution does not fit the motions: RMS residual 0.745216 degrees and 12.7938 mm, against at most 2.24426 degrees and 3.45666 mm (3 times the project's Tsai-Lenz on the same captures)"
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.7452159519586885
      translation_residual_mm: 12.793792978828304
  opencv_daniilidis:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9997734455193219, 0.01593087229783685, 0.014116123485344976, -0.0030634023157962453]
        - [-0.015882682075674698, 0.9998676683432682, -0.00351940504620851, 2.3313292952663625e-05]
        - [-0.01417032266769304, 0.003294405807767271, 0.9998941688228146, -0.00439704659352169]
        - [0, 0, 0, 1]
      translation_m: [-0.0030634023157962453, 2.3313292952663625e-05, -0.00439704659352169]
      quaternion_xyzw: [0.001703551675113319, 0.007072022361597225, -0.007953850643312397, 0.9999419086483731]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.7447694984432685
      translation_residual_mm: 1.1144200620019649
  opencv_shah:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9997651175002669, 0.016419644518127996, 0.01414585110819494, -0.0032248727619130246]
        - [-0.016371241154343574, 0.9998597482152093, -0.003530773581538499, -0.0004805599744801292]
        - [-0.014201841174412422, 0.003298359124787986, 0.9998937086182413, 0.0011306316606948428]
        - [0, 0, 0, 1]
      translation_m: [-0.0032248727619130246, -0.0004805599744801292, 0.0011306316606948428]
      quaternion_xyzw: [0.0017073859270993297, 0.007087349587485402, -0.008198214786840371, 0.9999398199808973]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.7447547251161095
      translation_residual_mm: 1.485858614930917
  opencv_li:
    usable: false
    reason: "OpenCV 4.6's solution does not fit the motions: RMS residual 0.744768 degrees and 14.33 mm, against at most 2.24426 degrees and 3.45666 mm (3 times the project's Tsai-Lenz on the same captures)"
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.7447676836564633
      translation_residual_mm: 14.329995279451065
  stereo_sgbm:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9998945700531892, 0.00560335116272479, -0.013395940948496615, -0.0016123565959410904]
        - [-0.005532922972048022, 0.999970707668939, 0.00528872077792027, -0.0009707279629062625]
        - [0.013425183109879764, -0.005214044478963825, 0.9998962837207855, 0.0011694903676715135]
        - [0, 0, 0, 1]
      translation_m: [-0.0016123565959410904, -0.0009707279629062625, 0.0011694903676715135]
      quaternion_xyzw: [-0.0026257695759759466, -0.006705480873220511, -0.0027841515160636336, 0.9999701947361873]
    diagnostics:
      captures_used: 1
      arm_method: "rigidcal"
      camera_method: "stereo_sgbm"
  stereo_left:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9999874404636035, 0.0044127063387951445, -0.0023763286427931673, -0.0027594773552851483]
        - [-0.004442297113647049, 0.9999108191574178, -0.012594432432463616, 0.0010623316695026433]
        - [0.0023205411879742913, 0.012604830610102043, 0.9999178632937236, 0.00040057905121877735]
        - [0, 0, 0, 1]
      translation_m: [-0.0027594773552851483, 0.0010623316695026433, 0.00040057905121877735]
      quaternion_xyzw: [0.006299960564603797, -0.0011742444475828446, -0.0022138017471219048, 0.9999770151001903]
    diagnostics:
      captures_used: 1
      arm_method: "rigidcal"
      camera_method: "stereo_left"
  stereo_joint:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9999870300322072, 0.004748060335333356, -0.0018427399214374339, -0.002822163384819127]
        - [-0.004767358170449624, 0.9999323137719046, -0.0106132073776078, 0.0008253523185244975]
        - [0.0017922230443425044, 0.01062185472587041, 0.9999419803862332, 0.0003869379232747938]
        - [0, 0, 0, 1]
      translation_m: [-0.002822163384819127, 0.0008253523185244975, 0.0003869379232747938]
      quaternion_xyzw: [0.005308857552932117, -0.0009087564943993502, -0.002378895863716909, 0.9999826653735485]
    diagnostics:
      captures_used: 1
      arm_method: "rigidcal"
      camera_method: "stereo_joint"
  tsai_charuco:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9999948999589925, 0.003031424054642528, 0.0010052483301621236, -0.0020107912482156863]
        - [-0.003031365895775868, 0.9999954036372143, -5.937381894188798e-05, 8.58064096899564e-05]
        - [-0.001005423696899066, 5.6326240628139975e-05, 0.9999994929751433, -0.005860550087141467]
        - [0, 0, 0, 1]
      translation_m: [-0.0020107912482156863, 8.58064096899564e-05, -0.005860550087141467]
      quaternion_xyzw: [2.8925051784368272e-05, 0.0005026686478836667, -0.0015156994207721935, 0.9999987245706055]
    diagnostics:
      captures_used: 15
      pairs_used: 105
      rotation_condition: 3.768204617957045
      rotation_residual_deg: 0.6945375666815108
      translation_residual_mm: 0.6230010711284112
      setup: "ChArUco: 15 captures of the 8 x 6 target"
      captures_unusable: 0
  opencv_park_charuco:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.999994581148292, 0.0031236122738517893, 0.001039576913843765, -0.002021209391013086]
        - [-0.0031235546766004694, 0.9999951200653239, -5.7023495219192706e-05, 0.00010178503044913958]
        - [-0.0010397499600670827, 5.3776010887706435e-05, 0.9999994580139335, -0.00586272944234372]
        - [0, 0, 0, 1]
      translation_m: [-0.002021209391013086, 0.00010178503044913958, -0.00586272944234372]
      quaternion_xyzw: [2.7699914062808374e-05, 0.0005198324229013153, -0.001561793853995972, 0.9999986449025255]
    diagnostics:
      captures_used: 15
      pairs_used: 105
      rotation_condition: .nan
      rotation_residual_deg: 0.6945382978639938
      translation_residual_mm: 0.6228897413153147
      setup: "ChArUco: 15 captures of the 8 x 6 target"
      captures_unusable: 0
  refined_charuco:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9998364062813302, 0.004976920816304874, -0.017389391410357793, 5.5554656118277246e-05]
        - [-0.005578077301651037, 0.9993823946919628, -0.034694585072812784, 0.004113580241298977]
        - [0.01720597942725726, 0.03478590862613869, 0.9992466636586794, -0.01252655011397853]
        - [0, 0, 0, 1]
      translation_m: [5.5554656118277246e-05, 0.004113580241298977, -0.01252655011397853]
      quaternion_xyzw: [0.017373456267304715, -0.008650502181269969, -0.0026392558319797595, 0.9998081646786012]
    diagnostics:
      captures_used: 15
      captures_rejected: 0
      rejected_captures: "[]"
      corners_used: 510
      iterations: 11
      reprojection_rms_start_px: 6.916791146940526
      reprojection_rms_px: 5.551638183069791
      predicted_rotation_sd_deg: 0.732604893013066
      predicted_translation_sd_mm: 1.4963920857458874
      rotation_residual_deg: 1.1933624784495076
      translation_residual_mm: 2.2381892033469817
      setup: "ChArUco: 15 captures of the 8 x 6 target"
      captures_unusable: 0
