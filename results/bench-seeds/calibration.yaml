format: rigidcal-calibration
version: 1
meta:
  generator: "rigidcal calibrate"
  version: "0.1.0"
  source_revision: "17c49832fc70"
  dataset: "/tmp/rigidcal-bench-6842/seed-1"
  arm_method: "rigidcal"
  camera_method: "rigidcal"
  dataset_provenance.generator: "rigidcal simulate"
  dataset_provenance.version: "0.1.0"
  dataset_provenance.source_revision: "17c49832fc70"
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
  dataset_provenance.predicted.camera_depth_plane_m: "0.0007631613848729197"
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
        - [0.005849207648883523, 0.9999794163911426, -0.0026369611127187087, 0.008425526545085524]
        - [-0.6579151564062617, 0.0018624523043127732, -0.753089754439893, -0.10980889086050086]
        - [-0.7530693419206523, 0.006139875034877194, 0.657912508008285, 0.0852923202224626]
        - [0, 0, 0, 1]
      translation_m: [0.008425526545085524, -0.10980889086050086, 0.0852923202224626]
      quaternion_xyzw: [0.29414037776896845, 0.29073215192301327, -0.6423007177434665, 0.6452953137830542]
    method: rigidcal
    by_method:
      rigidcal:
        usable: true
        reason: ""
        X_WB:
          matrix:
            - [0.005849207648883523, 0.9999794163911426, -0.0026369611127187087, 0.008425526545085524]
            - [-0.6579151564062617, 0.0018624523043127732, -0.753089754439893, -0.10980889086050086]
            - [-0.7530693419206523, 0.006139875034877194, 0.657912508008285, 0.0852923202224626]
            - [0, 0, 0, 1]
          translation_m: [0.008425526545085524, -0.10980889086050086, 0.0852923202224626]
          quaternion_xyzw: [0.29414037776896845, 0.29073215192301327, -0.6423007177434665, 0.6452953137830542]
        diagnostics:
          dots_used: 8
          plane_rms_mm: 0.028703183719879236
          singular_value_1_mm: 100.49884978449998
          singular_value_2_mm: 99.86987317451573
          singular_value_3_mm: 0.0811848633998797
          layout_rms_mm: 0.3409053289572009
          layout_max_mm: 0.47726636057026645
          above_distance_mm: 29.807247175148508
          fle_estimate_mm: 0.3837716524061834
          predicted_tre_centre_mm: 0.13568376892178943
          predicted_tre_dot_1_mm: 0.27136753784357887
      rigidcal_procrustes:
        usable: true
        reason: ""
        X_WB:
          matrix:
            - [0.004854795062639125, 0.9999810665058204, -0.0037812160451872745, 0.00825871328232538]
            - [-0.6579225241822277, 0.00034650645143960435, -0.753085541029016, -0.10982162171888041]
            - [-0.7530699722725549, 0.006143823171260557, 0.6579117496277556, 0.08529224440980505]
            - [0, 0, 0, 1]
          translation_m: [0.00825871328232538, -0.10982162171888041, 0.08529224440980505]
          quaternion_xyzw: [0.29436225088462203, 0.2905081589908643, -0.6427889327208575, 0.6448087024734224]
        diagnostics:
          dots_used: 8
          plane_rms_mm: 0.028703183719879236
          singular_value_1_mm: 100.49884978449998
          singular_value_2_mm: 99.86987317451573
          singular_value_3_mm: 0.0811848633998797
          layout_rms_mm: 0.3323560002360862
          layout_max_mm: 0.4224160198691778
          above_distance_mm: 29.807247175148508
          fle_estimate_mm: 0.3837716524061834
          predicted_tre_centre_mm: 0.13568376892178943
          predicted_tre_dot_1_mm: 0.1918858262030917
  PSM2:
    X_WB:
      matrix:
        - [0.0027371521795638174, -0.9998808537458995, -0.015191652652598149, 0.00013682965183119686]
        - [0.6638469868511748, -0.009544518992877197, 0.7478075154782884, 0.10802983267223486]
        - [-0.7478634140313071, -0.01213179580960254, 0.6637417671684315, 0.09291833429787166]
        - [0, 0, 0, 1]
      translation_m: [0.00013682965183119686, 0.10802983267223486, 0.09291833429787166]
      quaternion_xyzw: [-0.2951863411491162, 0.28459469498706746, 0.6462486235926822, 0.6436098197578868]
    method: rigidcal
    by_method:
      rigidcal:
        usable: true
        reason: ""
        X_WB:
          matrix:
            - [0.0027371521795638174, -0.9998808537458995, -0.015191652652598149, 0.00013682965183119686]
            - [0.6638469868511748, -0.009544518992877197, 0.7478075154782884, 0.10802983267223486]
            - [-0.7478634140313071, -0.01213179580960254, 0.6637417671684315, 0.09291833429787166]
            - [0, 0, 0, 1]
          translation_m: [0.00013682965183119686, 0.10802983267223486, 0.09291833429787166]
          quaternion_xyzw: [-0.2951863411491162, 0.28459469498706746, 0.6462486235926822, 0.6436098197578868]
        diagnostics:
          dots_used: 8
          plane_rms_mm: 0.024140071701768427
          singular_value_1_mm: 100.40998994743371
          singular_value_2_mm: 100.1568573565845
          singular_value_3_mm: 0.06827843359459974
          layout_rms_mm: 0.25706458867995385
          layout_max_mm: 0.42501065453808823
          above_distance_mm: 30.16492893513726
          fle_estimate_mm: 0.2917407769031266
          predicted_tre_centre_mm: 0.10314594084841626
          predicted_tre_dot_1_mm: 0.20629188169683252
      rigidcal_procrustes:
        usable: true
        reason: ""
        X_WB:
          matrix:
            - [0.002109477486996303, -0.9998713536790443, -0.01590050932415757, 3.4429249119260694e-05]
            - [0.6638493470603429, -0.010491259800685021, 0.7477927372443195, 0.1080299055919365]
            - [-0.7478633528341181, -0.012132994676925123, 0.6637418142078145, 0.09291834388676877]
            - [0, 0, 0, 1]
          translation_m: [3.4429249119260694e-05, 0.1080299055919365, 0.09291834388676877]
          quaternion_xyzw: [-0.2953214024922115, 0.28445449921934085, 0.6465530907283454, 0.6433039778934462]
        diagnostics:
          dots_used: 8
          plane_rms_mm: 0.024140071701768427
          singular_value_1_mm: 100.40998994743371
          singular_value_2_mm: 100.1568573565845
          singular_value_3_mm: 0.06827843359459974
          layout_rms_mm: 0.252654924117916
          layout_max_mm: 0.3909788523550955
          above_distance_mm: 30.16492893513726
          fle_estimate_mm: 0.2917407769031266
          predicted_tre_centre_mm: 0.10314594084841627
          predicted_tre_dot_1_mm: 0.1458703884515633
  ECM:
    X_WB:
      matrix:
        - [0.9999786363909533, -0.005452142177106809, -0.0036056771030102334, 0.016799468053261442]
        - [0.005466098842224137, 0.9999775633257665, 0.003872287245271371, 0.0007957717836207232]
        - [0.0035844839429958644, -0.003891913506678744, 0.9999860021440898, 0.24373385994034902]
        - [0, 0, 0, 1]
      translation_m: [0.016799468053261442, 0.0007957717836207232, 0.24373385994034902]
      quaternion_xyzw: [-0.001941064211775624, -0.0017975532484525451, 0.002729579975484394, 0.9999927752065024]
    method: rigidcal
    by_method:
      rigidcal:
        usable: true
        reason: ""
        X_WB:
          matrix:
            - [0.9999786363909533, -0.005452142177106809, -0.0036056771030102334, 0.016799468053261442]
            - [0.005466098842224137, 0.9999775633257665, 0.003872287245271371, 0.0007957717836207232]
            - [0.0035844839429958644, -0.003891913506678744, 0.9999860021440898, 0.24373385994034902]
            - [0, 0, 0, 1]
          translation_m: [0.016799468053261442, 0.0007957717836207232, 0.24373385994034902]
          quaternion_xyzw: [-0.001941064211775624, -0.0017975532484525451, 0.002729579975484394, 0.9999927752065024]
        diagnostics:
          dots_used: 8
          plane_rms_mm: 0.0064112209030345235
          singular_value_1_mm: 100.11610264680061
          singular_value_2_mm: 99.32757927399265
          singular_value_3_mm: 0.01813367110488261
          layout_rms_mm: 0.409779595149142
          layout_max_mm: 0.7118587993574851
          above_distance_mm: 30.006586141367233
          fle_estimate_mm: 0.47305243547244163
          predicted_tre_centre_mm: 0.1672492924896876
          predicted_tre_dot_1_mm: 0.3344985849793752
      rigidcal_procrustes:
        usable: true
        reason: ""
        X_WB:
          matrix:
            - [0.9999776090080219, -0.005637180906919392, -0.0036060607347672604, 0.01679940164047172]
            - [0.005651134550894832, 0.9999765394215208, 0.003871083162104599, 0.0007987495296362337]
            - [0.003584154138405877, -0.003891374819123436, 0.9999860054226404, 0.2437338547775766]
            - [0, 0, 0, 1]
          translation_m: [0.01679940164047172, 0.0007987495296362337, 0.2437338547775766]
          quaternion_xyzw: [-0.0019406290127576544, -0.00179756716552737, 0.0028220999760090616, 0.9999925192035417]
        diagnostics:
          dots_used: 8
          plane_rms_mm: 0.0064112209030345235
          singular_value_1_mm: 100.11610264680061
          singular_value_2_mm: 99.32757927399265
          singular_value_3_mm: 0.01813367110488261
          layout_rms_mm: 0.4096754264412334
          layout_max_mm: 0.706731599217152
          above_distance_mm: 30.006586141367233
          fle_estimate_mm: 0.47305243547244163
          predicted_tre_centre_mm: 0.1672492924896876
          predicted_tre_dot_1_mm: 0.23652621773622082
camera:
  X_WC:
    matrix:
      - [0.9855548521150359, 0.011452417052835917, -0.16896885990074484, 0.11571573764709943]
      - [0.010688307528970683, -0.9999281292328445, -0.005431063530291207, 0.002576542121489676]
      - [-0.16901891478374773, 0.003546619876984791, -0.9856064264871512, 0.3628013043715556]
      - [0, 0, 0, 1]
    translation_m: [0.11571573764709943, 0.002576542121489676, 0.3628013043715556]
    quaternion_xyzw: [0.9963796224124407, 0.005555293405188109, -0.08480396604914361, 0.002252576027583536]
  method: rigidcal
  by_method:
    rigidcal:
      usable: true
      reason: ""
      X_WC:
        matrix:
          - [0.9855548521150359, 0.011452417052835917, -0.16896885990074484, 0.11571573764709943]
          - [0.010688307528970683, -0.9999281292328445, -0.005431063530291207, 0.002576542121489676]
          - [-0.16901891478374773, 0.003546619876984791, -0.9856064264871512, 0.3628013043715556]
          - [0, 0, 0, 1]
        translation_m: [0.11571573764709943, 0.002576542121489676, 0.3628013043715556]
        quaternion_xyzw: [0.9963796224124407, 0.005555293405188109, -0.08480396604914361, 0.002252576027583536]
      diagnostics:
        dots_used: 8
        plane_rms_mm: 1.676659811041736e-14
        singular_value_1_mm: 100.00000000000001
        singular_value_2_mm: 100.00000000000001
        singular_value_3_mm: 4.742310088522268e-14
        layout_rms_mm: 5.067113943090955e-14
        layout_max_mm: 6.261478383854382e-14
        above_distance_mm: 29.999999999999993
        marker_pose_source: "images: marker aligned on the depth plane (method.md Step 2.2)"
        marker_found: true
        corner_reprojection_rms_px: 0.023918701995036533
        marker_side_px: 70.03958188421919
        viewing_angle_deg: 17.983496515511952
        depth_valid_fraction: 1
        depth_plane_inliers: 54328
        depth_plane_rms_mm: 0.43883709989904773
        expected_depth_rms_mm: 0.45780717812151367
        depth_correction_mm: 1.0204826876018238
        depth_correction_deg: 0.4077961468146465
    rigidcal_colour_range:
      usable: true
      reason: ""
      X_WC:
        matrix:
          - [0.9855548521150361, 0.011452417052835874, -0.16896885990074484, 0.11602582338219106]
          - [0.010688307528970641, -0.9999281292328446, -0.005431063530291186, 0.0025834465320217362]
          - [-0.1690189147837477, 0.003546619876984778, -0.9856064264871514, 0.3637735101531179]
          - [0, 0, 0, 1]
        translation_m: [0.11602582338219106, 0.0025834465320217362, 0.3637735101531179]
        quaternion_xyzw: [0.9963796224124407, 0.005555293405188087, -0.0848039660491436, 0.0022525760275835275]
      diagnostics:
        dots_used: 8
        plane_rms_mm: 5.656504586615148e-14
        singular_value_1_mm: 100.00000000000001
        singular_value_2_mm: 100.00000000000001
        singular_value_3_mm: 1.599901100403352e-13
        layout_rms_mm: 5.355858520790038e-14
        layout_max_mm: 6.546139416680337e-14
        above_distance_mm: 30.00000000000005
        marker_pose_source: "images: orientation from the depth plane, range from the colour pose"
        marker_found: true
        corner_reprojection_rms_px: 0.023918701995036533
        marker_side_px: 70.03958188421919
        viewing_angle_deg: 17.983496515511952
        depth_valid_fraction: 1
        depth_plane_inliers: 54328
        depth_plane_rms_mm: 0.43883709989904773
        expected_depth_rms_mm: 0.45780717812151367
        depth_correction_mm: 6.938893903907228e-15
        depth_correction_deg: 0.4077961468146465
hand_eye:
  rigidcal:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9849876385766093, 0.005988027095872208, -0.1725209998312518, 0.09934987049682242]
        - [-0.0059610590730295185, 0.9999820053112077, 0.0006744097445697656, -0.0007772212822316078]
        - [0.17252193375337388, 0.000364122609595378, 0.9850056090138382, -0.11941377975441864]
        - [0, 0, 0, 1]
      translation_m: [0.09934987049682242, -0.0007772212822316078, -0.11941377975441864]
      quaternion_xyzw: [-7.78645671925482e-05, -0.08658631202557501, -0.0029985465654732897, 0.9962398372005677]
    diagnostics:
      captures_used: 1
      arm_method: "rigidcal"
      camera_method: "rigidcal"
  rigidcal_procrustes:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9849886574634638, 0.005802991729645681, -0.17252150577626302, 0.09935010847483608]
        - [-0.0057785912504623015, 0.9999830966436164, 0.0006436693285627086, -0.0007560021847585764]
        - [0.17252232479155719, 0.00036292427600390553, 0.9850055409663876, -0.11941373350542708]
        - [0, 0, 0, 1]
      translation_m: [0.09935010847483608, -0.0007560021847585764, -0.11941373350542708]
      quaternion_xyzw: [-7.0451152891936e-05, -0.08658651484752773, -0.0029063232488890627, 0.9962400934354966]
    diagnostics:
      captures_used: 1
      arm_method: "rigidcal_procrustes"
      camera_method: "rigidcal"
  tsai:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9845590151411622, -0.02372269942036859, -0.17343811356353134, 0.10045629292570596]
        - [0.02127907385747538, 0.99964656907124, -0.01593543095955882, 0.005934090221272673]
        - [0.17375484660875984, 0.01199876978317363, 0.9847158386070861, -0.11600971879042461]
        - [0, 0, 0, 1]
      translation_m: [0.10045629292570596, 0.005934090221272673, -0.11600971879042461]
      quaternion_xyzw: [0.007010839158685294, -0.08713741349585734, 0.011294405636025531, 0.9961076024731826]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: 2.3101174031487384
      rotation_residual_deg: 0.4959704836343794
      translation_residual_mm: 2.9194685066571395
  opencv_tsai:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9845590151411618, -0.02372269942036859, -0.17343811356353123, 0.10044816641801467]
        - [0.021279073857475326, 0.9996465690712399, -0.015935430959559006, 0.005970579901235305]
        - [0.17375484660875973, 0.01199876978317382, 0.984715838607086, -0.11616902203892857]
        - [0, 0, 0, 1]
      translation_m: [0.10044816641801467, 0.005970579901235305, -0.11616902203892857]
      quaternion_xyzw: [0.007010839158685388, -0.08713741349585728, 0.011294405636025517, 0.9961076024731826]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.49597048363438
      translation_residual_mm: 2.9196020373098124
  opencv_park:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9845491105561668, -0.023802604502629846, -0.1734833851466827, 0.10044870346194419]
        - [0.021350196491704387, 0.9996441978719859, -0.01598895777164344, 0.005979723722430174]
        - [0.17380223822732166, 0.012038009791862508, 0.9847069961706503, -0.11616500773781453]
        - [0, 0, 0, 1]
      translation_m: [0.10044870346194419, 0.005979723722430174, -0.11616500773781453]
      quaternion_xyzw: [0.007034140201950951, -0.08716090170652409, 0.011332340253552807, 0.996104952376857]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.49597056472218864
      translation_residual_mm: 2.9187184243355575
  opencv_horaud:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.98455164265972, -0.023820579856306957, -0.17346654695172917, 0.1004495456673243]
        - [0.02137569476326308, 0.99964429004953, -0.015949076611483717, 0.005980458265433156]
        - [0.17378475942796298, 0.011994721617464604, 0.9847106092877667, -0.11616644934307098]
        - [0, 0, 0, 1]
      translation_m: [0.1004495456673243, 0.005980458265433156, -0.11616644934307098]
      quaternion_xyzw: [0.007013261053592118, -0.08715222042788617, 0.01134324224501867, 0.9961057351000717]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.49596938796557566
      translation_residual_mm: 2.9186655125808425
  opencv_andreff:
    usable: false
    reason: "OpenCV 4.6's solution does not fit the motions: RMS residual 0.496952 degrees and 24.6834 mm, against at most 1.49791 degrees and 8.85841 mm (3 times the project's Tsai-Lenz on the same captures)"
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.49695193802811766
      translation_residual_mm: 24.683437187737564
  opencv_daniilidis:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9845329186852069, -0.024190322521169143, -0.17352164222802208, 0.09996179815505686]
        - [0.021728536895693228, 0.999634696795261, -0.016073072121386547, 0.005964441374334797]
        - [0.17384706701454694, 0.012054097202553668, 0.98469888597026, -0.11689724766094592]
        - [0, 0, 0, 1]
      translation_m: [0.09996179815505686, 0.005964441374334797, -0.11689724766094592]
      quaternion_xyzw: [0.0070593186584469916, -0.0871821256620216, 0.01152465281247332, 0.9961007104518508]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.49598362954464714
      translation_residual_mm: 2.9246247256874174
  opencv_shah:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.984551691992816, -0.023820974874891397, -0.1734662127046454, 0.09959035622515028]
        - [0.021376149973238542, 0.9996442848358884, -0.01594879328558879, 0.005880807044165466]
        - [0.1737844239464662, 0.01199437163650624, 0.9847106727575567, -0.1174872187820286]
        - [0, 0, 0, 1]
      translation_m: [0.09959035622515028, 0.005880807044165466, -0.1174872187820286]
      quaternion_xyzw: [0.007013102012846479, -0.08715205115990655, 0.011343455479399175, 0.9961057486013045]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.49596938812043856
      translation_residual_mm: 2.947164341942795
  opencv_li:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9845389409025189, -0.023847708244513266, -0.1735348975221728, 0.10356213260027565]
        - [0.02141458755845129, 0.9996445571469135, -0.015880012791325032, 0.008241348103727427]
        - [0.1738519176950541, 0.011918312717654117, 0.9846996824086603, -0.11518299131579987]
        - [0, 0, 0, 1]
      translation_m: [0.10356213260027565, 0.008241348103727427, -0.11518299131579987]
      quaternion_xyzw: [0.006976771225738215, -0.08718648667616784, 0.011359845501016704, 0.9961028034869309]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.4959743121534057
      translation_residual_mm: 3.271590623992008
  rigidcal_colour_range:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9849876385766095, 0.005988027095872164, -0.1725209998312518, 0.09966346548104099]
        - [-0.005961059073029475, 0.9999820053112078, 0.0006744097445697443, -0.0007786501614405334]
        - [0.17252193375337388, 0.00036412260959539134, 0.9850056090138383, -0.12038488276639642]
        - [0, 0, 0, 1]
      translation_m: [0.09966346548104099, -0.0007786501614405334, -0.12038488276639642]
      quaternion_xyzw: [-7.786456719253953e-05, -0.08658631202557501, -0.002998546565473268, 0.9962398372005679]
    diagnostics:
      captures_used: 1
      arm_method: "rigidcal"
      camera_method: "rigidcal_colour_range"
  tsai_depth:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9848155069578405, 0.0017954007494390429, -0.173594912919474, 0.10095070356728418]
        - [-0.0021403080125478573, 0.9999960901143159, -0.0017996771077088574, -0.00013260546343080853]
        - [0.1735910030415813, 0.0021438965062478173, 0.9848154991523987, -0.11905718923281763]
        - [0, 0, 0, 1]
      translation_m: [0.10095070356728418, -0.00013260546343080853, -0.11905718923281763]
      quaternion_xyzw: [0.0009896579113603287, -0.08712790024452058, -0.000987684190635041, 0.9961961523997865]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: 2.305202934766875
      rotation_residual_deg: 0.29276210728252405
      translation_residual_mm: 0.3145892755680153
  tsai_charuco:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9838940331098257, 0.002024726067821784, -0.178741243408543, 0.10117533332121183]
        - [-0.0013202361649039332, 0.9999908856090611, 0.0040602555677275234, -0.002547715753385742]
        - [0.1787478351962636, -0.0037588805722802016, 0.9838877386315437, -0.11760684270032395]
        - [0, 0, 0, 1]
      translation_m: [0.10117533332121183, -0.002547715753385742, -0.11760684270032395]
      quaternion_xyzw: [-0.001962706627405827, -0.08973448872603508, -0.0008396297781543003, 0.9959634352412782]
    diagnostics:
      captures_used: 15
      pairs_used: 105
      rotation_condition: 1.5004616962486095
      rotation_residual_deg: 0.3403616447741508
      translation_residual_mm: 2.050875068823444
      setup: "ChArUco: 15 captures of the 8 x 6 target"
      captures_unusable: 0
  opencv_park_charuco:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9838844521083133, 0.0020115055490185557, -0.1787941239105748, 0.10123197815762877]
        - [-0.0012967885764225235, 0.9999906957611584, 0.004114210799484944, -0.002639021117950244]
        - [0.17880073612519598, -0.0038160498608902256, 0.983877906309796, -0.11748827502535755]
        - [0, 0, 0, 1]
      translation_m: [0.10123197815762877, -0.002639021117950244, -0.11748827502535755]
      quaternion_xyzw: [-0.001990605269721344, -0.0897612630022676, -0.0008304276494714396, 0.995960974910572]
    diagnostics:
      captures_used: 15
      pairs_used: 105
      rotation_condition: .nan
      rotation_residual_deg: 0.34036492766674775
      translation_residual_mm: 2.0510038379523103
      setup: "ChArUco: 15 captures of the 8 x 6 target"
      captures_unusable: 0
  refined_charuco:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9850198817357648, 0.0030855426708750774, -0.17241320138459645, 0.09956586123454059]
        - [-0.003135279859172353, 0.9999950848675165, -1.6155903631895094e-05, -1.0715706836241886e-06]
        - [0.17241230410113964, 0.0005564775240413258, 0.9850247142723378, -0.1194938916170425]
        - [0, 0, 0, 1]
      translation_m: [0.09956586123454059, -1.0715706836241886e-06, -0.1194938916170425]
      quaternion_xyzw: [0.00014369752136175423, -0.08653104769302919, -0.0015610628636044197, 0.9962479210612711]
    diagnostics:
      captures_used: 13
      captures_rejected: 2
      rejected_captures: "[2, 7]"
      corners_used: 442
      iterations: 6
      reprojection_rms_start_px: 0.2520372361511953
      reprojection_rms_px: 0.11515440198933917
      predicted_rotation_sd_deg: 0.014475873902064907
      predicted_translation_sd_mm: 0.0993679719215203
      rotation_residual_deg: 0.07035335671672256
      translation_residual_mm: 0.39188106261051525
      setup: "ChArUco: 15 captures of the 8 x 6 target"
      captures_unusable: 0
