format: rigidcal-calibration
version: 1
meta:
  generator: "rigidcal calibrate"
  version: "0.1.0"
  source_revision: "8f7bcf4046a3"
  dataset: "/tmp/rigidcal-bench-28012/seed-1"
  arm_method: "rigidcal"
  camera_method: "rigidcal"
  dataset_provenance.generator: "rigidcal simulate"
  dataset_provenance.version: "0.1.0"
  dataset_provenance.source_revision: "8f7bcf4046a3"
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
      - [0.9855380480372492, 0.01147948713478845, -0.1690650089345836, 0.11575215812442037]
      - [0.010717876098532812, -0.9999278903188744, -0.005416760506208029, 0.0025709024391507925]
      - [-0.16911499934324306, 0.003526405757615313, -0.9855900169236534, 0.3627889254862102]
      - [0, 0, 0, 1]
    translation_m: [0.11575215812442037, 0.0025709024391507925, 0.3627889254862102]
    quaternion_xyzw: [0.9963754256403277, 0.005569527976629886, -0.08485255646999044, 0.002243924838390096]
  method: rigidcal
  by_method:
    rigidcal:
      usable: true
      reason: ""
      X_WC:
        matrix:
          - [0.9855380480372492, 0.01147948713478845, -0.1690650089345836, 0.11575215812442037]
          - [0.010717876098532812, -0.9999278903188744, -0.005416760506208029, 0.0025709024391507925]
          - [-0.16911499934324306, 0.003526405757615313, -0.9855900169236534, 0.3627889254862102]
          - [0, 0, 0, 1]
        translation_m: [0.11575215812442037, 0.0025709024391507925, 0.3627889254862102]
        quaternion_xyzw: [0.9963754256403277, 0.005569527976629886, -0.08485255646999044, 0.002243924838390096]
      diagnostics:
        dots_used: 8
        plane_rms_mm: 5.463244494736165e-14
        singular_value_1_mm: 100.00000000000001
        singular_value_2_mm: 100.00000000000001
        singular_value_3_mm: 1.5452388918032066e-13
        layout_rms_mm: 8.872541532242124e-14
        layout_max_mm: 1.1198467883804104e-13
        above_distance_mm: 29.999999999999964
        marker_pose_source: "images: marker aligned on the depth plane (method.md Step 2.2)"
        marker_found: true
        corner_reprojection_rms_px: 0.019919062007246052
        marker_side_px: 70.05149583767675
        viewing_angle_deg: 18.014269068064195
        depth_valid_fraction: 1
        depth_plane_inliers: 54326
        depth_plane_rms_mm: 0.44013085042302685
        expected_depth_rms_mm: 0.45780717812151367
        depth_correction_mm: 0.9585378933576435
        depth_correction_deg: 0.4298500823772314
    rigidcal_colour_range:
      usable: true
      reason: ""
      X_WC:
        matrix:
          - [0.9855380480372492, 0.011479487134788519, -0.16906500893458362, 0.11604351345697922]
          - [0.010717876098532867, -0.9999278903188744, -0.005416760506208109, 0.002577373559406999]
          - [-0.1691149993432431, 0.003526405757615382, -0.9855900169236534, 0.3637020876228512]
          - [0, 0, 0, 1]
        translation_m: [0.11604351345697922, 0.002577373559406999, 0.3637020876228512]
        quaternion_xyzw: [0.9963754256403277, 0.005569527976629918, -0.08485255646999044, 0.002243924838390134]
      diagnostics:
        dots_used: 8
        plane_rms_mm: 7.35923960993762e-15
        singular_value_1_mm: 100.00000000000003
        singular_value_2_mm: 100.00000000000003
        singular_value_3_mm: 2.0815072930254135e-14
        layout_rms_mm: 4.547040079562088e-14
        layout_max_mm: 5.637184056103667e-14
        above_distance_mm: 30.00000000000002
        marker_pose_source: "images: orientation from the depth plane, range from the colour pose"
        marker_found: true
        corner_reprojection_rms_px: 0.019919062007246052
        marker_side_px: 70.05149583767675
        viewing_angle_deg: 18.014269068064195
        depth_valid_fraction: 1
        depth_plane_inliers: 54326
        depth_plane_rms_mm: 0.44013085042302685
        expected_depth_rms_mm: 0.45780717812151367
        depth_correction_mm: 6.938893903907228e-15
        depth_correction_deg: 0.4298500823772314
hand_eye:
  rigidcal:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9849706530695067, 0.006015025591079328, -0.17261700976140595, 0.09938621501946295]
        - [-0.005991092493345018, 0.9999818356742554, 0.0006596455736468296, -0.0007714308967568059]
        - [0.17261784207481803, 0.0003844329399358946, 0.984988798316381, -0.11940124815046504]
        - [0, 0, 0, 1]
      translation_m: [0.09938621501946295, -0.0007714308967568059, -0.11940124815046504]
      quaternion_xyzw: [-6.906314141371296e-05, -0.08663484329120762, -0.0030128712476377474, 0.9962355754363703]
    diagnostics:
      captures_used: 1
      arm_method: "rigidcal"
      camera_method: "rigidcal"
  rigidcal_procrustes:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9849716774765895, 0.005829990247859862, -0.17261751296627875, 0.09938645192052369]
        - [-0.005808627698086415, 0.9999829320268115, 0.0006288873721804907, -0.0007502050592030496]
        - [0.1726182331424423, 0.00038323461707025783, 0.9849887302492395, -0.11940120189426137]
        - [0, 0, 0, 1]
      translation_m: [0.09938645192052369, -0.0007502050592030496, -0.11940120189426137]
      quaternion_xyzw: [-6.164523172499023e-05, -0.08663504530642031, -0.0029206482944371475, 0.9962358329924498]
    diagnostics:
      captures_used: 1
      arm_method: "rigidcal_procrustes"
      camera_method: "rigidcal"
  tsai:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.984356235620997, -0.02819338711957709, -0.1739193327861671, 0.1004372822619883]
        - [0.025270651256811806, 0.9995001263897273, -0.018997145363866458, 0.007311259117581945]
        - [0.17436798897480138, 0.014304903692263837, 0.9845766471693498, -0.11624573318305949]
        - [0, 0, 0, 1]
      translation_m: [0.1004372822619883, 0.007311259117581945, -0.11624573318305949]
      quaternion_xyzw: [0.008358559414157647, -0.08741745191805254, 0.013419064410620353, 0.9960463103164524]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: 2.308532213515745
      rotation_residual_deg: 0.5072445044448972
      translation_residual_mm: 3.0962420979677576
  opencv_tsai:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9843562356209973, -0.028193387119577185, -0.1739193327861671, 0.10042313102569865]
        - [0.02527065125681192, 0.9995001263897273, -0.018997145363866583, 0.007349954968607918]
        - [0.17436798897480144, 0.014304903692263943, 0.9845766471693499, -0.11643622191216574]
        - [0, 0, 0, 1]
      translation_m: [0.10042313102569865, 0.007349954968607918, -0.11643622191216574]
      quaternion_xyzw: [0.008358559414157706, -0.08741745191805256, 0.013419064410620405, 0.9960463103164524]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.5072445044448967
      translation_residual_mm: 3.0964190492978556
  opencv_park:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9843454851182141, -0.0282804608130353, -0.1739660353735476, 0.10042351586773657]
        - [0.025347640991586318, 0.9994970232232901, -0.019057745510089763, 0.007359899878634266]
        - [0.17441749632290252, 0.014349777140009484, 0.984567225166714, -0.11643215662633886]
        - [0, 0, 0, 1]
      translation_m: [0.10042351586773657, 0.007359899878634266, -0.11643215662633886]
      quaternion_xyzw: [0.008385057069007017, -0.08744185630802141, 0.013460282549054398, 0.9960433893044291]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.5072446050339955
      translation_residual_mm: 3.095382616287917
  opencv_horaud:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.98434804975698, -0.028298986890606753, -0.1739485104293662, 0.10042439919926391]
        - [0.025374325962252052, 0.9994971648519048, -0.019014758346235117, 0.007360635342480607]
        - [0.17439914140153168, 0.014303314090433858, 0.9845711526773668, -0.11643369845466305]
        - [0, 0, 0, 1]
      translation_m: [0.10042439919926391, 0.007360635342480607, -0.11643369845466305]
      quaternion_xyzw: [0.008362598694609152, -0.08743277763167234, 0.013471618949500667, 0.9960442218202779]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.5072432937562552
      translation_residual_mm: 3.095324626935146
  opencv_andreff:
    usable: false
    reason: "OpenCV 4.6's solution does not fit the motions: RMS residual 0.508297 degrees and 25.291 mm, against at most 1.53173 degrees and 9.38873 mm (3 times the project's Tsai-Lenz on the same captures)"
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.5082974202734454
      translation_residual_mm: 25.290980789955707
  opencv_daniilidis:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9843249909057591, -0.028730668976095074, -0.17400822089362142, 0.0999524561434536]
        - [0.025787710748100517, 0.9994839918045187, -0.019150563983264726, 0.007308935782248811]
        - [0.1744686397400679, 0.014363105050470917, 0.9845579693245896, -0.11708055796776097]
        - [0, 0, 0, 1]
      translation_m: [0.0999524561434536, 0.007308935782248811, -0.11708055796776097]
      quaternion_xyzw: [0.008411744418531472, -0.08746575268950985, 0.01368380990725753, 0.9960380203630366]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.507261764618865
      translation_residual_mm: 3.0993581295186807
  opencv_shah:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.984348097613238, -0.02829934561547006, -0.17394818125791217, 0.09959176006528828]
        - [0.025374759451850918, 0.9994971607621504, -0.019014394840738857, 0.007181290742727716]
        - [0.17439880821828982, 0.014302890132242452, 0.9845712178536941, -0.11759619079449747]
        - [0, 0, 0, 1]
      translation_m: [0.09959176006528828, 0.007181290742727716, -0.11759619079449747]
      quaternion_xyzw: [0.008362400932052209, -0.08743261018524431, 0.013471817604766536, 0.9960442354922148]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.5072432939304204
      translation_residual_mm: 3.120621889249796
  opencv_li:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9843347299848564, -0.02832537514763292, -0.17401957495749054, 0.10366615698829602]
        - [0.025414320839241555, 0.9994976751315655, -0.018934352454602524, 0.009606413480304098]
        - [0.1744684832338489, 0.01421515140056108, 0.9845601443430154, -0.11522299900674741]
        - [0, 0, 0, 1]
      translation_m: [0.10366615698829602, 0.009606413480304098, -0.11522299900674741]
      quaternion_xyzw: [0.008320314150849396, -0.08746828111334697, 0.01348832112044681, 0.9960412327634129]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.5072491582974709
      translation_residual_mm: 3.4479160016297765
  rigidcal_colour_range:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9849706530695067, 0.0060150255910793975, -0.17261700976140598, 0.09968086640000397]
        - [-0.005991092493345074, 0.9999818356742554, 0.0006596455736469094, -0.0007727584688342622]
        - [0.17261784207481806, 0.0003844329399358259, 0.984988798316381, -0.12031337407077441]
        - [0, 0, 0, 1]
      translation_m: [0.09968086640000397, -0.0007727584688342622, -0.12031337407077441]
      quaternion_xyzw: [-6.906314141375023e-05, -0.08663484329120763, -0.0030128712476377786, 0.9962355754363703]
    diagnostics:
      captures_used: 1
      arm_method: "rigidcal"
      camera_method: "rigidcal_colour_range"
  tsai_depth:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9848193049972268, 0.002116355696941588, -0.1735697483530555, 0.10096671647177766]
        - [-0.0024190324802527367, 0.9999959001437502, -0.0015323111792486385, -0.00022110484314711784]
        - [0.17356579382654427, 0.0019289204894424603, 0.9848203869128151, -0.11893273349170318]
        - [0, 0, 0, 1]
      translation_m: [0.10096671647177766, -0.00022110484314711784, -0.11893273349170318]
      quaternion_xyzw: [0.0008686110552827829, -0.08711516549044182, -0.0011381752762592685, 0.9961972184329004]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: 2.3054884280926524
      rotation_residual_deg: 0.2942431011776079
      translation_residual_mm: 0.31949324807840357
