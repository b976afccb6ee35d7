format: rigidcal-calibration
version: 1
meta:
  generator: "rigidcal calibrate"
  version: "0.1.0"
  source_revision: "4aa7b5a4b22d"
  dataset: "/tmp/rigidcal-bench-10016"
  arm_method: "rigidcal"
  camera_method: "rigidcal"
  dataset_provenance.generator: "rigidcal simulate"
  dataset_provenance.version: "0.1.0"
  dataset_provenance.source_revision: "4aa7b5a4b22d"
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
  dataset_provenance.config.noise.depth_ripple_mm: "0.5"
  dataset_provenance.config.noise.depth_ripple_length_px: "200"
  dataset_provenance.config.noise.depth_edge_window_px: "10"
  dataset_provenance.config.noise.depth_drift_mm: "0.3"
  dataset_provenance.config.noise.color_depth_extrinsic_mm: "0.5"
  dataset_provenance.config.noise.color_depth_extrinsic_deg: "0.1"
  dataset_provenance.config.noise.intrinsics_focal_px: "5"
  dataset_provenance.config.noise.intrinsics_principal_px: "3"
  dataset_provenance.config.noise.intrinsics_k1: "0.02"
  dataset_provenance.config.noise.stereo_epipolar_px: "0"
  dataset_provenance.config.noise.lens_blur_px: "0"
  dataset_provenance.config.procedure.ecm_calibration_jp: "[0, 0, 0, 0]"
  dataset_provenance.config.procedure.ecm_further_jp: "[[0.12, 0, 0, 0.2], [0, 0.12, 0, -0.2], [-0.1, -0.08, 0.02, 0.3], [0.08, -0.12, 0, -0.3]]"
  dataset_provenance.config.procedure.charuco_captures: "15"
  dataset_provenance.config.procedure.park_jp.PSM1: "[0, 0, 0, 0, 0, 0]"
  dataset_provenance.config.procedure.park_jp.PSM2: "[0, 0, 0, 0, 0, 0]"
  dataset_provenance.predicted.touch_fle_m: "0.0003535533905932738"
  dataset_provenance.predicted.touch_systematic_m: "0.0011067"
  dataset_provenance.predicted.camera_depth_plane_m: "0.0019913963695109196"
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
        - [0.0005665699389248539, 0.9999899300561164, -0.004451829384427292, -0.014293896392674234]
        - [-0.6778803599554828, -0.0028887985546605377, -0.7351665610115408, -0.10871283055765406]
        - [-0.7351720183638176, 0.003434330979147873, 0.6778718970318778, 0.08862520688393263]
        - [0, 0, 0, 1]
      translation_m: [-0.014293896392674234, -0.10871283055765406, 0.08862520688393263]
      quaternion_xyzw: [0.2852996106997465, 0.28225552894254213, -0.6481115115563858, 0.6472151242856085]
    method: rigidcal
    by_method:
      rigidcal:
        usable: true
        reason: ""
        X_WB:
          matrix:
            - [0.0005665699389248539, 0.9999899300561164, -0.004451829384427292, -0.014293896392674234]
            - [-0.6778803599554828, -0.0028887985546605377, -0.7351665610115408, -0.10871283055765406]
            - [-0.7351720183638176, 0.003434330979147873, 0.6778718970318778, 0.08862520688393263]
            - [0, 0, 0, 1]
          translation_m: [-0.014293896392674234, -0.10871283055765406, 0.08862520688393263]
          quaternion_xyzw: [0.2852996106997465, 0.28225552894254213, -0.6481115115563858, 0.6472151242856085]
        diagnostics:
          dots_used: 8
          plane_rms_mm: 0.12194565629996422
          singular_value_1_mm: 100.74607590314422
          singular_value_2_mm: 99.53992327691682
          singular_value_3_mm: 0.3449144020237949
          layout_rms_mm: 0.5279890846998525
          layout_max_mm: 0.9448178345562652
          above_distance_mm: 29.810125696141426
          fle_estimate_mm: 0.5084914155514696
          predicted_tre_centre_mm: 0.1797788640557954
          predicted_tre_dot_1_mm: 0.3595577281115908
      rigidcal_procrustes:
        usable: true
        reason: ""
        X_WB:
          matrix:
            - [0.004513665368619996, 0.9999897984779607, -0.00017252520652699666, -0.013660851460896722]
            - [-0.6778603978857104, 0.0029328270137887746, -0.73518479275889, -0.10879482650972208]
            - [-0.7351767867684379, 0.0034353261437535705, 0.6778667204776465, 0.08862442755383149]
            - [0, 0, 0, 1]
          translation_m: [-0.013660851460896722, -0.10879482650972208, 0.08862442755383149]
          quaternion_xyzw: [0.2844794007820179, 0.28308675400286826, -0.6462236896182383, 0.6490980690273341]
        diagnostics:
          dots_used: 8
          plane_rms_mm: 0.12194565629996422
          singular_value_1_mm: 100.74607590314422
          singular_value_2_mm: 99.53992327691682
          singular_value_3_mm: 0.3449144020237949
          layout_rms_mm: 0.4403664834738822
          layout_max_mm: 0.658300546620667
          above_distance_mm: 29.810125696141426
          fle_estimate_mm: 0.5084914155514696
          predicted_tre_centre_mm: 0.1797788640557954
          predicted_tre_dot_1_mm: 0.2542457077757348
  PSM2:
    X_WB:
      matrix:
        - [-0.012762067763183279, -0.9998993800176734, -0.006193501972298425, -0.0028287586027004007]
        - [0.6676122449644566, -0.013131835656913381, 0.744393340422789, 0.1148545211696076]
        - [-0.7443997716280726, 0.005365140497020053, 0.6677126592086756, 0.1080090077721227]
        - [0, 0, 0, 1]
      translation_m: [-0.0028287586027004007, 0.1148545211696076, 0.1080090077721227]
      quaternion_xyzw: [-0.28838217207598604, 0.28806144001653294, 0.6506932001006259, 0.6406673777766001]
    method: rigidcal
    by_method:
      rigidcal:
        usable: true
        reason: ""
        X_WB:
          matrix:
            - [-0.012762067763183279, -0.9998993800176734, -0.006193501972298425, -0.0028287586027004007]
            - [0.6676122449644566, -0.013131835656913381, 0.744393340422789, 0.1148545211696076]
            - [-0.7443997716280726, 0.005365140497020053, 0.6677126592086756, 0.1080090077721227]
            - [0, 0, 0, 1]
          translation_m: [-0.0028287586027004007, 0.1148545211696076, 0.1080090077721227]
          quaternion_xyzw: [-0.28838217207598604, 0.28806144001653294, 0.6506932001006259, 0.6406673777766001]
        diagnostics:
          dots_used: 8
          plane_rms_mm: 0.12876357330232172
          singular_value_1_mm: 100.8307353005361
          singular_value_2_mm: 99.50970179352223
          singular_value_3_mm: 0.36419838340753113
          layout_rms_mm: 0.5208284704547526
          layout_max_mm: 0.748221271503903
          above_distance_mm: 29.48140437634193
          fle_estimate_mm: 0.5445180844015627
          predicted_tre_centre_mm: 0.1925162149795269
          predicted_tre_dot_1_mm: 0.3850324299590538
      rigidcal_procrustes:
        usable: true
        reason: ""
        X_WB:
          matrix:
            - [-0.009816365057658927, -0.9999476111011458, -0.002900694773111223, -0.0023206559582139756]
            - [0.6676621839434824, -0.008713788234479214, 0.7444133784574429, 0.11486588867887912]
            - [-0.744399655500239, 0.005370749269574671, 0.6677127435832038, 0.10800903129917244]
            - [0, 0, 0, 1]
          translation_m: [-0.0023206559582139756, 0.11486588867887912, 0.10800903129917244]
          quaternion_xyzw: [-0.2877432360602141, 0.2886995987354228, 0.6492770781560332, 0.642102521076476]
        diagnostics:
          dots_used: 8
          plane_rms_mm: 0.12876357330232172
          singular_value_1_mm: 100.8307353005361
          singular_value_2_mm: 99.50970179352223
          singular_value_3_mm: 0.36419838340753113
          layout_rms_mm: 0.47156649391179234
          layout_max_mm: 0.7423230574504334
          above_distance_mm: 29.48140437634193
          fle_estimate_mm: 0.5445180844015627
          predicted_tre_centre_mm: 0.1925162149795269
          predicted_tre_dot_1_mm: 0.27225904220078134
  ECM:
    X_WB:
      matrix:
        - [0.9996632688859692, -0.025377746886558188, -0.005414684033326798, -0.015660789597859836]
        - [0.025370574356962952, 0.9996771498462745, -0.001389255925595224, -0.0026570392523952353]
        - [0.005448192086994672, 0.001251414476012747, 0.9999843754603335, 0.2326979711426382]
        - [0, 0, 0, 1]
      translation_m: [-0.015660789597859836, -0.0026570392523952353, 0.2326979711426382]
      quaternion_xyzw: [0.0006602233260817319, -0.0027159482677600708, 0.012688151245251795, 0.9999155957120303]
    method: rigidcal
    by_method:
      rigidcal:
        usable: true
        reason: ""
        X_WB:
          matrix:
            - [0.9996632688859692, -0.025377746886558188, -0.005414684033326798, -0.015660789597859836]
            - [0.025370574356962952, 0.9996771498462745, -0.001389255925595224, -0.0026570392523952353]
            - [0.005448192086994672, 0.001251414476012747, 0.9999843754603335, 0.2326979711426382]
            - [0, 0, 0, 1]
          translation_m: [-0.015660789597859836, -0.0026570392523952353, 0.2326979711426382]
          quaternion_xyzw: [0.0006602233260817319, -0.0027159482677600708, 0.012688151245251795, 0.9999155957120303]
        diagnostics:
          dots_used: 8
          plane_rms_mm: 0.12229679673553763
          singular_value_1_mm: 99.49640912856357
          singular_value_2_mm: 99.39796448313788
          singular_value_3_mm: 0.34590757715636594
          layout_rms_mm: 0.49510441285693735
          layout_max_mm: 0.7199740950571581
          above_distance_mm: 29.830659821619225
          fle_estimate_mm: 0.5705278887988801
          predicted_tre_centre_mm: 0.2017120695128663
          predicted_tre_dot_1_mm: 0.40342413902573254
      rigidcal_procrustes:
        usable: true
        reason: ""
        X_WB:
          matrix:
            - [0.9996792466353592, -0.024743217715641308, -0.005401576032690125, -0.015659217705332996]
            - [0.024736042995455454, 0.9996930494478392, -0.0013910652778408932, -0.00264831947981277]
            - [0.005434337446970637, 0.0012570054719847465, 0.9999844438358808, 0.2326981763295688]
            - [0, 0, 0, 1]
          translation_m: [-0.015659217705332996, -0.00264831947981277, 0.2326981763295688]
          quaternion_xyzw: [0.0006620709250714526, -0.002709196218396204, 0.012370809923792402, 0.9999195892569411]
        diagnostics:
          dots_used: 8
          plane_rms_mm: 0.12229679673553763
          singular_value_1_mm: 99.49640912856357
          singular_value_2_mm: 99.39796448313788
          singular_value_3_mm: 0.34590757715636594
          layout_rms_mm: 0.4940916452673334
          layout_max_mm: 0.7206227296704407
          above_distance_mm: 29.830659821619225
          fle_estimate_mm: 0.5705278887988801
          predicted_tre_centre_mm: 0.2017120695128663
          predicted_tre_dot_1_mm: 0.28526394439944003
camera:
  X_WC:
    matrix:
      - [0.9866342928919543, 0.006632536326199982, -0.16281517604779694, 0.08291877293900757]
      - [0.005527775279033022, -0.9999585305633728, -0.007237461848242119, 0.0027987355919103485]
      - [-0.16285642692278982, 0.006240722347764438, -0.9866300408940122, 0.3520893331098236]
      - [0, 0, 0, 1]
    translation_m: [0.08291877293900757, 0.0027987355919103485, 0.3520893331098236]
    quaternion_xyzw: [0.996647237535596, 0.0030503048489106677, -0.08169179392296141, 0.0033808813410585435]
  method: rigidcal
  by_method:
    rigidcal:
      usable: true
      reason: ""
      X_WC:
        matrix:
          - [0.9866342928919543, 0.006632536326199982, -0.16281517604779694, 0.08291877293900757]
          - [0.005527775279033022, -0.9999585305633728, -0.007237461848242119, 0.0027987355919103485]
          - [-0.16285642692278982, 0.006240722347764438, -0.9866300408940122, 0.3520893331098236]
          - [0, 0, 0, 1]
        translation_m: [0.08291877293900757, 0.0027987355919103485, 0.3520893331098236]
        quaternion_xyzw: [0.996647237535596, 0.0030503048489106677, -0.08169179392296141, 0.0033808813410585435]
      diagnostics:
        dots_used: 8
        plane_rms_mm: 1.1191426027829018e-14
        singular_value_1_mm: 100.00000000000003
        singular_value_2_mm: 100.00000000000001
        singular_value_3_mm: 3.1654132941702103e-14
        layout_rms_mm: 4.067225549467709e-14
        layout_max_mm: 5.637184056103667e-14
        above_distance_mm: 29.999999999999986
        marker_pose_source: "images: marker aligned on the depth plane (method.md Step 2.2)"
        marker_found: true
        corner_reprojection_rms_px: 0.05005486093671404
        marker_side_px: 75.2780106512083
        viewing_angle_deg: 10.251037360668365
        depth_valid_fraction: 1
        depth_plane_inliers: 60962
        depth_plane_rms_mm: 0.4327584493952793
        expected_depth_rms_mm: 0.4352936966458202
        depth_correction_mm: 0.6881926227958899
        depth_correction_deg: 3.0130842042989094
    rigidcal_colour_range:
      usable: true
      reason: ""
      X_WC:
        matrix:
          - [0.9866342928919544, 0.00663253632619986, -0.162815176047797, 0.08307652520050948]
          - [0.005527775279032901, -0.9999585305633729, -0.007237461848242099, 0.002804060162611534]
          - [-0.16285642692278987, 0.006240722347764437, -0.9866300408940122, 0.35275918007668144]
          - [0, 0, 0, 1]
        translation_m: [0.08307652520050948, 0.002804060162611534, 0.35275918007668144]
        quaternion_xyzw: [0.996647237535596, 0.003050304848910607, -0.08169179392296144, 0.0033808813410585383]
      diagnostics:
        dots_used: 8
        plane_rms_mm: 5.6121253705063695e-14
        singular_value_1_mm: 100.00000000000003
        singular_value_2_mm: 100.00000000000001
        singular_value_3_mm: 1.587348762541648e-13
        layout_rms_mm: 9.924568939667263e-14
        layout_max_mm: 1.679728361529715e-13
        above_distance_mm: 30.00000000000004
        marker_pose_source: "images: orientation from the depth plane, range from the colour pose"
        marker_found: true
        corner_reprojection_rms_px: 0.05005486093671404
        marker_side_px: 75.2780106512083
        viewing_angle_deg: 10.251037360668365
        depth_valid_fraction: 1
        depth_plane_inliers: 60962
        depth_plane_rms_mm: 0.4327584493952793
        expected_depth_rms_mm: 0.4352936966458202
        depth_correction_mm: 0
        depth_correction_deg: 3.0130842042989094
hand_eye:
  rigidcal:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.985553300516416, -0.01870072188980789, -0.1683299582427312, 0.09933652224318917]
        - [0.01971127764704703, 0.9997963187059671, 0.004334355259665237, -0.003101612828069133]
        - [0.1682146170067292, -0.007589736675012071, 0.985721176866199, -0.1195472823254092]
        - [0, 0, 0, 1]
      translation_m: [0.09933652224318917, -0.003101612828069133, -0.1195472823254092]
      quaternion_xyzw: [-0.002991861638260123, -0.0844420530946415, 0.009637915280488981, 0.9963772874881008]
    diagnostics:
      captures_used: 1
      arm_method: "rigidcal"
      camera_method: "rigidcal"
  rigidcal_procrustes:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9855678108611663, -0.018066197259987815, -0.16831429740486004, 0.09933119291283789]
        - [0.019086052039818762, 0.9998079714250456, 0.0044432974769494735, -0.0031562402087673214]
        - [0.16820170276148158, -0.007591626406676727, 0.9857233660599914, -0.11954838853183702]
        - [0, 0, 0, 1]
      translation_m: [0.09933119291283789, -0.0031562402087673214, -0.11954838853183702]
      quaternion_xyzw: [-0.003019659588818586, -0.08443458193164691, 0.009321799367337322, 0.9963808443996457]
    diagnostics:
      captures_used: 1
      arm_method: "rigidcal_procrustes"
      camera_method: "rigidcal"
  tsai:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9908177677319864, -0.03636750042351335, -0.13022118130146543, 0.0830487840103577]
        - [0.03694819235659472, 0.9993150894868289, 0.002045239719804942, 0.0016313737419648734]
        - [0.1300576111889783, -0.006837897109283465, 0.9914828596274062, -0.15792030511885405]
        - [0, 0, 0, 1]
      translation_m: [0.0830487840103577, 0.0016313737419648734, -0.15792030511885405]
      quaternion_xyzw: [-0.002225905307464263, -0.06521974802051114, 0.018371189459254225, 0.9976993180370304]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: 2.22283334757068
      rotation_residual_deg: 0.8229152608842476
      translation_residual_mm: 3.6727164441540596
  opencv_tsai:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9908177677319865, -0.03636750042351331, -0.13022118130146537, 0.08315338708037626]
        - [0.03694819235659468, 0.9993150894868288, 0.0020452397198050688, 0.0017192655964523226]
        - [0.13005761118897824, -0.006837897109283585, 0.9914828596274063, -0.1582300059172091]
        - [0, 0, 0, 1]
      translation_m: [0.08315338708037626, 0.0017192655964523226, -0.1582300059172091]
      quaternion_xyzw: [-0.0022259053074643246, -0.06521974802051111, 0.018371189459254204, 0.9976993180370304]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.8229152608842486
      translation_residual_mm: 3.6734062768264053
  opencv_park:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9908216980705937, -0.036336651188870306, -0.13019988637815771, 0.08315373485218366]
        - [0.03692473111029562, 0.9993158331571224, 0.002104717063744488, 0.0017154316318738518]
        - [0.13003432956315492, -0.006892995130162283, 0.9914855317921674, -0.15823163133388343]
        - [0, 0, 0, 1]
      translation_m: [0.08315373485218366, 0.0017154316318738518, -0.15823163133388343]
      quaternion_xyzw: [-0.002254613121097197, -0.06520851802940032, 0.01835756359414055, 0.9977002384258364]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.8229173298449529
      translation_residual_mm: 3.673266517024974
  opencv_horaud:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.990817595057161, -0.036326957049595356, -0.130233810958063, 0.08315230720985596]
        - [0.0369042310573306, 0.9993167628996469, 0.002021167444349164, 0.0017168039836836894]
        - [0.13007140752375515, -0.006808786917490938, 0.9914812501331033, -0.15822927881674603]
        - [0, 0, 0, 1]
      translation_m: [0.08315230720985596, 0.0017168039836836894, -0.15822927881674603]
      quaternion_xyzw: [-0.0022125790613464636, -0.06522637064367161, 0.018350014824894595, 0.9976993044111426]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.8229147858358257
      translation_residual_mm: 3.673379969499631
  opencv_andreff:
    usable: false
    reason: "OpenCV 4.6's solution does not fit the motions: RMS residual 0.826482 degrees and 33.6168 mm, against at most 2.47875 degrees and 11.1181 mm (3 times the project's Tsai-Lenz on the same captures)"
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.8264817355683839
      translation_residual_mm: 33.61680741739738
  opencv_daniilidis:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.990810402235016, -0.036379061113267906, -0.1302739833405075, 0.08373766891356266]
        - [0.03696531687878029, 0.9993143759338633, 0.002084082523478923, 0.0013345216154616755]
        - [0.13010884739685102, -0.006880549718621924, 0.9914758423000696, -0.15446549491599068]
        - [0, 0, 0, 1]
      translation_m: [0.08373766891356266, 0.0013345216154616755, -0.15446549491599068]
      quaternion_xyzw: [-0.0022463304010721797, -0.06524594125073539, 0.01837841214026834, 0.9976974266365717]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.822916766163962
      translation_residual_mm: 3.72588817677211
  opencv_shah:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9908175395890825, -0.03632957461294598, -0.13023350279816254, 0.08412481302041057]
        - [0.03690713811614556, 0.9993166513872591, 0.002023219273993515, 0.0008909758087333468]
        - [0.13007100521912004, -0.006811187018228665, 0.9914812864258662, -0.1504903907022892]
        - [0, 0, 0, 1]
      translation_m: [0.08412481302041057, 0.0008909758087333468, -0.1504903907022892]
      quaternion_xyzw: [-0.0022136946468107655, -0.06522619368840733, 0.018351399466554043, 0.9976992880375087]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.8229147882908067
      translation_residual_mm: 3.8970064606715265
  opencv_li:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9907874062069182, -0.036396414818678065, -0.1304439216296167, 0.090486452307981]
        - [0.037021370017538385, 0.9993116674881023, 0.0023684138517298357, 0.004243598955072184]
        - [0.1302679310643698, -0.007175807306168782, 0.9914528601631616, -0.1472092897368137]
        - [0, 0, 0, 1]
      translation_m: [0.090486452307981, 0.004243598955072184, -0.1472092897368137]
      quaternion_xyzw: [-0.0023915766585406967, -0.06532878599442674, 0.018396918683170716, 0.9976913267461763]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.822964066961196
      translation_residual_mm: 5.10905610591379
  rigidcal_colour_range:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9855533005164161, -0.018700721889808015, -0.16832995824273125, 0.0994980131504533]
        - [0.019711277647047155, 0.9997963187059672, 0.004334355259665216, -0.0031037683242550267]
        - [0.16821461700672927, -0.007589736675012069, 0.985721176866199, -0.1202162555137942]
        - [0, 0, 0, 1]
      translation_m: [0.0994980131504533, -0.0031037683242550267, -0.1202162555137942]
      quaternion_xyzw: [-0.002991861638260117, -0.08444205309464153, 0.009637915280489044, 0.9963772874881008]
    diagnostics:
      captures_used: 1
      arm_method: "rigidcal"
      camera_method: "rigidcal_colour_range"
  tsai_depth:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9842816758213612, -0.039753267691074554, -0.17207341558234562, 0.09748139949458645]
        - [0.03958092073743785, 0.9992065309958725, -0.00443386160941283, 0.0017329832416040705]
        - [0.17211314114811083, -0.0024466554879121667, 0.9850741497578005, -0.12092216195796203]
        - [0, 0, 0, 1]
      translation_m: [0.09748139949458645, 0.0017329832416040705, -0.12092216195796203]
      quaternion_xyzw: [0.0004987653977881679, -0.08638678344618245, 0.01991194955652981, 0.9960625427872281]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: 2.3152811335504975
      rotation_residual_deg: 0.5084942730929954
      translation_residual_mm: 1.808063612053925
  tsai_charuco:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.987579483855912, 0.00041245738881263636, -0.15711967714386482, 0.0930053154291876]
        - [-0.000569322042984809, 0.9999993834761173, -0.0009533728528398457, -0.0012518981420646716]
        - [0.15711918705015393, 0.0010309831655144711, 0.9875791098106574, -0.11293520872413247]
        - [0, 0, 0, 1]
      translation_m: [0.0930053154291876, -0.0012518981420646716, -0.11293520872413247]
      quaternion_xyzw: [0.0004976366991042896, -0.07880480602340723, -0.00024621059485754497, 0.996889910815468]
    diagnostics:
      captures_used: 15
      pairs_used: 105
      rotation_condition: 1.505435743900949
      rotation_residual_deg: 0.8740539378401443
      translation_residual_mm: 2.5351633329105003
      setup: "ChArUco: 15 captures of the 8 x 6 target"
      captures_unusable: 0
  opencv_park_charuco:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9875788339535798, 0.0004036603478650893, -0.15712378491242673, 0.0929056567024968]
        - [-0.0005609754251645815, 0.9999993848510468, -0.0009568720406700135, -0.0012236447787986457]
        - [0.1571233020065943, 0.0010331291562118011, 0.9875784528890305, -0.11311158400108079]
        - [0, 0, 0, 1]
      translation_m: [0.0929056567024968, -0.0012236447787986457, -0.11311158400108079]
      quaternion_xyzw: [0.0004990524786267613, -0.07880688105811756, -0.00024191134872522872, 0.9968897471252347]
    diagnostics:
      captures_used: 15
      pairs_used: 105
      rotation_condition: .nan
      rotation_residual_deg: 0.8740539196353622
      translation_residual_mm: 2.53627473886319
      setup: "ChArUco: 15 captures of the 8 x 6 target"
      captures_unusable: 0
  refined_charuco:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9865937718833376, -0.005623694965246079, -0.16309844676129473, 0.09651137803122509]
        - [0.0037205908410578915, 0.9999214165040962, -0.011971550452467162, 0.0032348063042526133]
        - [0.16315295426317744, 0.011204234528980391, 0.9865371653636861, -0.12286125688792505]
        - [0, 0, 0, 1]
      translation_m: [0.09651137803122509, 0.0032348063042526133, -0.12286125688792505]
      quaternion_xyzw: [0.005813562065452316, -0.08183898712880083, 0.0023439803888308354, 0.9966258517807874]
    diagnostics:
      captures_used: 12
      captures_rejected: 3
      rejected_captures: "[6, 7, 13]"
      corners_used: 418
      iterations: 7
      reprojection_rms_start_px: 3.525457861411896
      reprojection_rms_px: 1.940150125845579
      predicted_rotation_sd_deg: 0.2658335519988488
      predicted_translation_sd_mm: 1.6856055880899858
      rotation_residual_deg: 0.7553162184940936
      translation_residual_mm: 3.5758480520077986
      setup: "ChArUco: 15 captures of the 8 x 6 target"
      captures_unusable: 0
