format: rigidcal-calibration
version: 1
meta:
  generator: "rigidcal calibrate"
  version: "0.1.0"
  source_revision: "4aa7b5a4b22d"
  dataset: "/tmp/rigidcal-bench-11146/seed-1"
  arm_method: "rigidcal"
  camera_method: "rigidcal"
  dataset_provenance.generator: "rigidcal simulate"
  dataset_provenance.version: "0.1.0"
  dataset_provenance.source_revision: "4aa7b5a4b22d"
  dataset_provenance.seed: "1"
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
  dataset_provenance.predicted.camera_depth_plane_m: "0.0020924394717030757"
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
        - [0.010229169522841417, 0.9999424755765143, -0.003226395633749917, 0.008380283076789962]
        - [-0.6566047959386291, 0.004283347522718038, -0.7542226427815536, -0.10994796696212447]
        - [-0.7541654367851025, 0.009833538117693625, 0.6566108402142198, 0.08520212397280748]
        - [0, 0, 0, 1]
      translation_m: [0.008380283076789962, -0.10994796696212447, 0.08520212397280748]
      quaternion_xyzw: [0.29552283405259216, 0.29044936640732105, -0.6407219215792177, 0.6463596826186986]
    method: rigidcal
    by_method:
      rigidcal:
        usable: true
        reason: ""
        X_WB:
          matrix:
            - [0.010229169522841417, 0.9999424755765143, -0.003226395633749917, 0.008380283076789962]
            - [-0.6566047959386291, 0.004283347522718038, -0.7542226427815536, -0.10994796696212447]
            - [-0.7541654367851025, 0.009833538117693625, 0.6566108402142198, 0.08520212397280748]
            - [0, 0, 0, 1]
          translation_m: [0.008380283076789962, -0.10994796696212447, 0.08520212397280748]
          quaternion_xyzw: [0.29552283405259216, 0.29044936640732105, -0.6407219215792177, 0.6463596826186986]
        diagnostics:
          dots_used: 8
          plane_rms_mm: 0.10664762407597062
          singular_value_1_mm: 100.38241159620299
          singular_value_2_mm: 99.87979271655928
          singular_value_3_mm: 0.3016450327262102
          layout_rms_mm: 0.4356248650210854
          layout_max_mm: 0.7232976255108423
          above_distance_mm: 29.67238469172853
          fle_estimate_mm: 0.495936893872489
          predicted_tre_centre_mm: 0.17534017034891505
          predicted_tre_dot_1_mm: 0.3506803406978301
      rigidcal_procrustes:
        usable: true
        reason: ""
        X_WB:
          matrix:
            - [0.011186989765801729, 0.9999351544125176, -0.0021303121824423135, 0.008540085627027174]
            - [-0.6565864048121731, 0.005738854339869079, -0.7542289828471799, -0.10993596883610289]
            - [-0.7541678488743768, 0.009836285929179811, 0.6566080285857874, 0.08520173828379127]
            - [0, 0, 0, 1]
          translation_m: [0.008540085627027174, -0.10993596883610289, 0.08520173828379127]
          quaternion_xyzw: [0.29531343807899496, 0.2906646848123623, -0.640250377680505, 0.6468256860800015]
        diagnostics:
          dots_used: 8
          plane_rms_mm: 0.10664762407597062
          singular_value_1_mm: 100.38241159620299
          singular_value_2_mm: 99.87979271655928
          singular_value_3_mm: 0.3016450327262102
          layout_rms_mm: 0.42949394876752256
          layout_max_mm: 0.7268950739846185
          above_distance_mm: 29.67238469172853
          fle_estimate_mm: 0.495936893872489
          predicted_tre_centre_mm: 0.17534017034891508
          predicted_tre_dot_1_mm: 0.2479684469362445
  PSM2:
    X_WB:
      matrix:
        - [0.0021260417314008274, -0.9999159295917377, -0.01279115691592728, 0.0005000181530109477]
        - [0.66298905096006, -0.008166406603904426, 0.7485845497405478, 0.1080969968681241]
        - [-0.748626073720142, -0.010071918976602139, 0.6629159510786369, 0.09290411513981695]
        - [0, 0, 0, 1]
      translation_m: [0.0005000181530109477, 0.1080969968681241, 0.09290411513981695]
      quaternion_xyzw: [-0.29469327157939507, 0.2858284453068213, 0.6459404608690998, 0.6435983969460563]
    method: rigidcal
    by_method:
      rigidcal:
        usable: true
        reason: ""
        X_WB:
          matrix:
            - [0.0021260417314008274, -0.9999159295917377, -0.01279115691592728, 0.0005000181530109477]
            - [0.66298905096006, -0.008166406603904426, 0.7485845497405478, 0.1080969968681241]
            - [-0.748626073720142, -0.010071918976602139, 0.6629159510786369, 0.09290411513981695]
            - [0, 0, 0, 1]
          translation_m: [0.0005000181530109477, 0.1080969968681241, 0.09290411513981695]
          quaternion_xyzw: [-0.29469327157939507, 0.2858284453068213, 0.6459404608690998, 0.6435983969460563]
        diagnostics:
          dots_used: 8
          plane_rms_mm: 0.14983955995004034
          singular_value_1_mm: 100.24820944486468
          singular_value_2_mm: 99.96738157676462
          singular_value_3_mm: 0.423810275722727
          layout_rms_mm: 0.5522142121700577
          layout_max_mm: 1.0962425097795117
          above_distance_mm: 29.800860299697174
          fle_estimate_mm: 0.5072983884974386
          predicted_tre_centre_mm: 0.17935706529577322
          predicted_tre_dot_1_mm: 0.35871413059154644
      rigidcal_procrustes:
        usable: true
        reason: ""
        X_WB:
          matrix:
            - [-0.002300349823069217, -0.9998388571381347, -0.017803599282162866, -0.00022381238532730684]
            - [0.6629636541638448, -0.014853511045133494, 0.7485042194051778, 0.10810099973712907]
            - [-0.7486480492517253, -0.010081317688696245, 0.6628909905748047, 0.09290053349589728]
            - [0, 0, 0, 1]
          translation_m: [-0.00022381238532730684, 0.10810099973712907, 0.09290053349589728]
          quaternion_xyzw: [-0.2956611957322349, 0.2848490162362909, 0.6480827206929312, 0.6414314323656508]
        diagnostics:
          dots_used: 8
          plane_rms_mm: 0.14983955995004034
          singular_value_1_mm: 100.24820944486468
          singular_value_2_mm: 99.96738157676462
          singular_value_3_mm: 0.423810275722727
          layout_rms_mm: 0.4393332917376892
          layout_max_mm: 0.8631387585834995
          above_distance_mm: 29.800860299697174
          fle_estimate_mm: 0.5072983884974386
          predicted_tre_centre_mm: 0.17935706529577322
          predicted_tre_dot_1_mm: 0.2536491942487193
  ECM:
    X_WB:
      matrix:
        - [0.9999803750353402, -0.0055091911114428516, -0.0029830114780487857, 0.016927025908204392]
        - [0.005538082988009812, 0.9999369810688339, 0.009765425119491963, 0.0022021747795707715]
        - [0.002929023898586017, -0.009781753638488726, 0.9999478676984904, 0.24371447278801694]
        - [0, 0, 0, 1]
      translation_m: [0.016927025908204392, 0.0022021747795707715, 0.24371447278801694]
      quaternion_xyzw: [-0.004886877019526379, -0.0014780337448394116, 0.0027618650544638116, 0.9999831528334195]
    method: rigidcal
    by_method:
      rigidcal:
        usable: true
        reason: ""
        X_WB:
          matrix:
            - [0.9999803750353402, -0.0055091911114428516, -0.0029830114780487857, 0.016927025908204392]
            - [0.005538082988009812, 0.9999369810688339, 0.009765425119491963, 0.0022021747795707715]
            - [0.002929023898586017, -0.009781753638488726, 0.9999478676984904, 0.24371447278801694]
            - [0, 0, 0, 1]
          translation_m: [0.016927025908204392, 0.0022021747795707715, 0.24371447278801694]
          quaternion_xyzw: [-0.004886877019526379, -0.0014780337448394116, 0.0027618650544638116, 0.9999831528334195]
        diagnostics:
          dots_used: 8
          plane_rms_mm: 0.10795661456536443
          singular_value_1_mm: 99.88574739983322
          singular_value_2_mm: 98.82105731381087
          singular_value_3_mm: 0.3053474169324464
          layout_rms_mm: 0.8820225230345119
          layout_max_mm: 1.4037750506028817
          above_distance_mm: 29.66429653943714
          fle_estimate_mm: 0.7672086686344246
          predicted_tre_centre_mm: 0.2712492260882523
          predicted_tre_dot_1_mm: 0.5424984521765046
      rigidcal_procrustes:
        usable: true
        reason: ""
        X_WB:
          matrix:
            - [0.9998481833292899, -0.017147756055365893, -0.0030926938718220227, 0.01690116836992271]
            - [0.01717711531066085, 0.9998051133851589, 0.009730465481906068, 0.002399153107892844]
            - [0.002925235498793717, -0.009782111794289002, 0.9999478752845675, 0.24371440785947443]
            - [0, 0, 0, 1]
          translation_m: [0.01690116836992271, 0.002399153107892844, 0.24371440785947443]
          quaternion_xyzw: [-0.004878387529804689, -0.0015045573519738517, 0.008581645677245332, 0.9999501452571293]
        diagnostics:
          dots_used: 8
          plane_rms_mm: 0.10795661456536443
          singular_value_1_mm: 99.88574739983322
          singular_value_2_mm: 98.82105731381087
          singular_value_3_mm: 0.3053474169324464
          layout_rms_mm: 0.6644221970410492
          layout_max_mm: 1.1143283412907012
          above_distance_mm: 29.66429653943714
          fle_estimate_mm: 0.7672086686344246
          predicted_tre_centre_mm: 0.2712492260882523
          predicted_tre_dot_1_mm: 0.3836043343172123
camera:
  X_WC:
    matrix:
      - [0.9860994996113922, 0.011967419514512887, -0.16572434261847493, 0.1137989885730576]
      - [0.010821149045133975, -0.9999108872824793, -0.00781794265187747, 0.0039173785212737785]
      - [-0.16580313507140026, 0.005915941525125567, -0.9861411268354882, 0.36381379690451526]
      - [0, 0, 0, 1]
    translation_m: [0.1137989885730576, 0.0039173785212737785, 0.36381379690451526]
    quaternion_xyzw: [0.9965128591404829, 0.005717078397589011, -0.08317190155875809, 0.0034454859390497116]
  method: rigidcal
  by_method:
    rigidcal:
      usable: true
      reason: ""
      X_WC:
        matrix:
          - [0.9860994996113922, 0.011967419514512887, -0.16572434261847493, 0.1137989885730576]
          - [0.010821149045133975, -0.9999108872824793, -0.00781794265187747, 0.0039173785212737785]
          - [-0.16580313507140026, 0.005915941525125567, -0.9861411268354882, 0.36381379690451526]
          - [0, 0, 0, 1]
        translation_m: [0.1137989885730576, 0.0039173785212737785, 0.36381379690451526]
        quaternion_xyzw: [0.9965128591404829, 0.005717078397589011, -0.08317190155875809, 0.0034454859390497116]
      diagnostics:
        dots_used: 8
        plane_rms_mm: 1.0009157018527321e-14
        singular_value_1_mm: 100
        singular_value_2_mm: 99.99999999999999
        singular_value_3_mm: 2.831017120704638e-14
        layout_rms_mm: 4.3363364931958984e-14
        layout_max_mm: 6.245581091849539e-14
        above_distance_mm: 29.999999999999996
        marker_pose_source: "images: marker aligned on the depth plane (method.md Step 2.2)"
        marker_found: true
        corner_reprojection_rms_px: 0.04744997301886097
        marker_side_px: 70.3614440648317
        viewing_angle_deg: 16.235796166387367
        depth_valid_fraction: 1
        depth_plane_inliers: 54467
        depth_plane_rms_mm: 0.44812548954556664
        expected_depth_rms_mm: 0.45780717812151367
        depth_correction_mm: 1.612341914873245
        depth_correction_deg: 1.2091060645684764
    rigidcal_colour_range:
      usable: true
      reason: ""
      X_WC:
        matrix:
          - [0.986099499611392, 0.01196741951451284, -0.16572434261847482, 0.11428029740918996]
          - [0.010821149045133935, -0.9999108872824792, -0.00781794265187745, 0.003933946936515475]
          - [-0.16580313507140018, 0.0059159415251255525, -0.986141126835488, 0.3653525346152165]
          - [0, 0, 0, 1]
        translation_m: [0.11428029740918996, 0.003933946936515475, 0.3653525346152165]
        quaternion_xyzw: [0.9965128591404828, 0.005717078397588989, -0.08317190155875803, 0.0034454859390497024]
      diagnostics:
        dots_used: 8
        plane_rms_mm: 5.383578098078309e-14
        singular_value_1_mm: 99.99999999999999
        singular_value_2_mm: 99.99999999999999
        singular_value_3_mm: 1.5227058320794196e-13
        layout_rms_mm: 8.82785076591128e-14
        layout_max_mm: 1.1631705747361535e-13
        above_distance_mm: 29.999999999999936
        marker_pose_source: "images: orientation from the depth plane, range from the colour pose"
        marker_found: true
        corner_reprojection_rms_px: 0.04744997301886097
        marker_side_px: 70.3614440648317
        viewing_angle_deg: 16.235796166387367
        depth_valid_fraction: 1
        depth_plane_inliers: 54467
        depth_plane_rms_mm: 0.44812548954556664
        expected_depth_rms_mm: 0.45780717812151367
        depth_correction_mm: 0
        depth_correction_deg: 1.2091060645684764
hand_eye:
  rigidcal:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.985655682749786, 0.00643579553457256, -0.16864594747248016, 0.09723050291830544]
        - [-0.006998274023378831, 0.999971754876613, -0.002741096437703593, -5.850633253918873e-06]
        - [0.16862354291067144, 0.0038820078341325077, 0.9856728822441191, -0.12051859634066453]
        - [0, 0, 0, 1]
      translation_m: [0.09723050291830544, -5.850633253918873e-06, -0.12051859634066453]
      quaternion_xyzw: [0.0016617482551573213, -0.08462149532286127, -0.0033706311619640245, 0.9964060818600163]
    diagnostics:
      captures_used: 1
      arm_method: "rigidcal"
      camera_method: "rigidcal"
  rigidcal_procrustes:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9856517771227516, -0.005203804323161551, -0.16871127607640357, 0.09725966116518055]
        - [0.0044798768563821525, 0.9999790547278946, -0.0046712748644197315, 0.001319253521193752]
        - [0.16873205077315298, 0.0038484446304387723, 0.9856544447806305, -0.12050598401058518]
        - [0, 0, 0, 1]
      translation_m: [0.09725966116518055, 0.001319253521193752, -0.12050598401058518]
      quaternion_xyzw: [0.0021376163258907768, -0.08466527154700525, 0.002429656867999697, 0.9964041946709273]
    diagnostics:
      captures_used: 1
      arm_method: "rigidcal_procrustes"
      camera_method: "rigidcal"
  tsai:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9904639112010281, -0.02705802435394952, -0.13508924430325286, 0.08518568055839351]
        - [0.027416404128953017, 0.9996237852673389, 0.0007929138891288123, 0.0014925416168645976]
        - [0.13501696705599928, -0.004489013907164986, 0.9908331178160836, -0.14957730597319366]
        - [0, 0, 0, 1]
      translation_m: [0.08518568055839351, 0.0014925416168645976, -0.14957730597319366]
      quaternion_xyzw: [-0.001323642474919482, -0.06768817520480899, 0.01365120276493131, 0.9976122511131831]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: 2.244444144478267
      rotation_residual_deg: 0.6552581032343969
      translation_residual_mm: 3.539290708693636
  opencv_tsai:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9904639112010277, -0.027058024353949526, -0.13508924430325292, 0.0854509625671491]
        - [0.02741640412895303, 0.9996237852673387, 0.0007929138891287677, 0.0013897832881075711]
        - [0.1350169670559993, -0.004489013907164946, 0.9908331178160833, -0.14931445016901643]
        - [0, 0, 0, 1]
      translation_m: [0.0854509625671491, 0.0013897832881075711, -0.14931445016901643]
      quaternion_xyzw: [-0.001323642474919461, -0.06768817520480902, 0.013651202764931317, 0.997612251113183]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.6552581032343968
      translation_residual_mm: 3.54104529674109
  opencv_park:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9904678284083328, -0.02701234609407517, -0.1350696636798021, 0.08544952278832509]
        - [0.027369037762141335, 0.9996250900593184, 0.0007842804816675653, 0.0013859872837087596]
        - [0.13499783946439853, -0.004473531311312534, 0.9908357940938303, -0.14931636993675637]
        - [0, 0, 0, 1]
      translation_m: [0.08544952278832509, 0.0013859872837087596, -0.14931636993675637]
      quaternion_xyzw: [-0.0013175977368175143, -0.067678407851314, 0.013627872414456083, 0.9976132407603512]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.6552583106478914
      translation_residual_mm: 3.5410080046619115
  opencv_horaud:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9904608749397255, -0.02703623026688429, -0.13511586682025756, 0.08545064172412309]
        - [0.02739199621866741, 0.9996244689723541, 0.0007743222169285073, 0.0013888995652824102]
        - [0.1350441918661816, -0.00446802917348674, 0.9908295024667537, -0.1493122665868665]
        - [0, 0, 0, 1]
      translation_m: [0.08545064172412309, 0.0013888995652824102, -0.1493122665868665]
      quaternion_xyzw: [-0.001313725676996519, -0.06770172000376888, 0.013639634843666489, 0.9976115033392048]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.6552575654826197
      translation_residual_mm: 3.541491132964634
  opencv_andreff:
    usable: false
    reason: "OpenCV 4.6's solution does not fit the motions: RMS residual 0.657213 degrees and 29.552 mm, against at most 1.97577 degrees and 10.7179 mm (3 times the project's Tsai-Lenz on the same captures)"
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.657212826808356
      translation_residual_mm: 29.551985493823096
  opencv_daniilidis:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9904698344118638, -0.027273365024888252, -0.13500248397846037, 0.0860661401877505]
        - [0.027629192752462582, 0.9996179501848164, 0.0007624802641442161, 0.0012188230538798172]
        - [0.13493011090183882, -0.004485223352871358, 0.9908449666539626, -0.14764894865471587]
        - [0, 0, 0, 1]
      translation_m: [0.0860661401877505, 0.0012188230538798172, -0.14764894865471587]
      quaternion_xyzw: [-0.0013150639798785958, -0.06764456578135088, 0.013758470638869402, 0.997613746804173]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.6552694272681419
      translation_residual_mm: 3.566039943674353
  opencv_shah:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.990460846957675, -0.02703600199414493, -0.13511611761761877, 0.08671516806112946]
        - [0.027391755613642373, 0.9996244756300228, 0.0007742388551500029, 0.0009385114001343706]
        - [0.1350444458994447, -0.0044679209454653035, 0.9908294683315272, -0.14534278145275636]
        - [0, 0, 0, 1]
      translation_m: [0.08671516806112946, 0.0009385114001343706, -0.14534278145275636]
      quaternion_xyzw: [-0.0013136776740203958, -0.06770184698518308, 0.013639517438585417, 0.997611496390156]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.6552575655252452
      translation_residual_mm: 3.6508172420572595
  opencv_li:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9904580190049548, -0.027023935948048715, -0.13513925956085435, 0.09184187554206757]
        - [0.027403934936085166, 0.999623988190331, 0.0009521472972787159, 0.0039527562706056455]
        - [0.13506271483573484, -0.004646409402180085, 0.9908261572752651, -0.14271329515794848]
        - [0, 0, 0, 1]
      translation_m: [0.09184187554206757, 0.0039527562706056455, -0.14271329515794848]
      quaternion_xyzw: [-0.001402991389752835, -0.06771228084718271, 0.013639557177370476, 0.9976106661005774]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.6552691603471092
      translation_residual_mm: 4.620796119494551
  rigidcal_colour_range:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9856556827497858, 0.006435795534572513, -0.16864594747248005, 0.09771639038497026]
        - [-0.006998274023378791, 0.9999717548766129, -0.0027410964377036114, -4.713357179211494e-06]
        - [0.16862354291067133, 0.0038820078341325207, 0.985672882244119, -0.1220559832557897]
        - [0, 0, 0, 1]
      translation_m: [0.09771639038497026, -4.713357179211494e-06, -0.1220559832557897]
      quaternion_xyzw: [0.0016617482551573293, -0.08462149532286121, -0.0033706311619640023, 0.9964060818600163]
    diagnostics:
      captures_used: 1
      arm_method: "rigidcal"
      camera_method: "rigidcal_colour_range"
  tsai_depth:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9850870889426948, -0.01280716118126284, -0.17157914739526078, 0.09832996137778878]
        - [0.013475529696947075, 0.9999054708101518, 0.0027312164534467904, -0.0001404991165998154]
        - [0.17152794902812243, -0.005002605961499986, 0.9851665527390786, -0.1238810553108425]
        - [0, 0, 0, 1]
      translation_m: [0.09832996137778878, -0.0001404991165998154, -0.1238810553108425]
      quaternion_xyzw: [-0.0019407082125085322, -0.0860985324038371, 0.0065953200497061186, 0.9962629061261797]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: 2.303470869316464
      rotation_residual_deg: 0.5072840426718107
      translation_residual_mm: 2.184027901335089
  tsai_charuco:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9880429714870551, 0.0009389763324273237, -0.15417588922551162, 0.09263927974942122]
        - [-0.0010995247988754599, 0.9999989384904004, -0.000956066571434367, -0.0006704655789608435]
        - [0.1541748278424424, 0.0011141550697715782, 0.9880429550977191, -0.12745379472379778]
        - [0, 0, 0, 1]
      translation_m: [0.09263927974942122, -0.0006704655789608435, -0.12745379472379778]
      quaternion_xyzw: [0.0005191095586552768, -0.07731916306069579, -0.0005111556180875613, 0.9970061264951152]
    diagnostics:
      captures_used: 15
      pairs_used: 105
      rotation_condition: 1.4907094760629747
      rotation_residual_deg: 0.6273483269554875
      translation_residual_mm: 2.12590451501642
      setup: "ChArUco: 15 captures of the 8 x 6 target"
      captures_unusable: 0
  opencv_park_charuco:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9880395858217063, 0.0009435877472811563, -0.1541975566973519, 0.09277062582801535]
        - [-0.0011011714881971196, 0.999998955143912, -0.0009365534891929705, -0.0007317963209312623]
        - [0.15419651186269823, 0.0010951498745466193, 0.9880395925144548, -0.12724119017524974]
        - [0, 0, 0, 1]
      translation_m: [0.09277062582801535, -0.0007317963209312623, -0.12724119017524974]
      quaternion_xyzw: [0.0005094515042606259, -0.07733009893914301, -0.0005127252762174065, 0.9970052825186124]
    diagnostics:
      captures_used: 15
      pairs_used: 105
      rotation_condition: .nan
      rotation_residual_deg: 0.6273481604254211
      translation_residual_mm: 2.1282269451685614
      setup: "ChArUco: 15 captures of the 8 x 6 target"
      captures_unusable: 0
  refined_charuco:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.987502421691068, -0.0003447936750927911, -0.15760345260049638, 0.09481908070587962]
        - [-0.000770351022154289, 0.9999751014014135, -0.007014494745526547, 0.0024613674164193893]
        - [0.15760194704881644, 0.007048240528952577, 0.9874775686525077, -0.12704746254274865]
        - [0, 0, 0, 1]
      translation_m: [0.09481908070587962, 0.0024613674164193893, -0.12704746254274865]
      quaternion_xyzw: [0.0035267420215756707, -0.07904921102996157, -0.00010672397290986027, 0.996864470696116]
    diagnostics:
      captures_used: 14
      captures_rejected: 1
      rejected_captures: "[7]"
      corners_used: 481
      iterations: 7
      reprojection_rms_start_px: 2.1442132408572165
      reprojection_rms_px: 2.0364924543868153
      predicted_rotation_sd_deg: 0.2532855718037355
      predicted_translation_sd_mm: 1.7263973393569814
      rotation_residual_deg: 0.6465741419402281
      translation_residual_mm: 2.442559668700009
      setup: "ChArUco: 15 captures of the 8 x 6 target"
      captures_unusable: 0
