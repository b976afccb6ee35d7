format: rigidcal-calibration
version: 1
meta:
  generator: "rigidcal calibrate"
  version: "0.1.0"
  source_revision: "83d27919da61-dirty"
  dataset: "../../work/wt-harden/examples/synthetic"
  arm_method: "rigidcal"
  camera_method: "rigidcal"
  dataset_provenance.generator: "rigidcal synthesize (analytic stand-in, no rendering)"
  dataset_provenance.version: "0.1.0"
  dataset_provenance.source_revision: "3db88799ef62-dirty"
  dataset_provenance.seed: "7"
  dataset_provenance.noise.touch_sigma_m: "5e-04"
  dataset_provenance.noise.marker_lateral_sigma_m: "1e-04"
  dataset_provenance.noise.marker_depth_sigma_m: "0.001"
  dataset_provenance.noise.marker_tilt_sigma_rad: "0.008726646259971648"
  dataset_provenance.noise.marker_roll_sigma_rad: "0.0017453292519943296"
  dataset_provenance.noise.ecm_position_sigma_m: "1e-04"
  dataset_provenance.noise.ecm_rotation_sigma_rad: "0.00034906585039886593"
  dataset_provenance.predicted.touch_fle_m: "0.0008660254037844386"
  dataset_provenance.ecm_motions: "4"
  dataset_provenance.ecm_motion_rad: "0.17453292519943295"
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
        - [0.9553111633800201, -0.27352563565121296, 0.11209062299368554, -0.12069088980419142]
        - [0.2955718700757314, 0.878455635476617, -0.37543703349471, 0.01998274708727798]
        - [0.004225013780758348, 0.3917900242999724, 0.920044958747984, 0.10966813340692043]
        - [0, 0, 0, 1]
      translation_m: [-0.12069088980419142, 0.01998274708727798, 0.10966813340692043]
      quaternion_xyzw: [0.19799657140681703, 0.027836636599151993, 0.1468657208910123, 0.9687378073561262]
    method: rigidcal
    by_method:
      rigidcal:
        usable: true
        reason: ""
        X_WB:
          matrix:
            - [0.9553111633800201, -0.27352563565121296, 0.11209062299368554, -0.12069088980419142]
            - [0.2955718700757314, 0.878455635476617, -0.37543703349471, 0.01998274708727798]
            - [0.004225013780758348, 0.3917900242999724, 0.920044958747984, 0.10966813340692043]
            - [0, 0, 0, 1]
          translation_m: [-0.12069088980419142, 0.01998274708727798, 0.10966813340692043]
          quaternion_xyzw: [0.19799657140681703, 0.027836636599151993, 0.1468657208910123, 0.9687378073561262]
        diagnostics:
          dots_used: 8
          plane_rms_mm: 0.24092341819761226
          singular_value_1_mm: 100.49176601383428
          singular_value_2_mm: 100.27004156195628
          singular_value_3_mm: 0.6814343310166965
          layout_rms_mm: 0.6723708199200644
          layout_max_mm: 1.0774209655794689
          above_distance_mm: 40.062426597759895
          fle_estimate_mm: 0.7650179079743039
          predicted_tre_centre_mm: 0.27047467522888824
          predicted_tre_dot_1_mm: 0.5409493504577765
      rigidcal_procrustes:
        usable: true
        reason: ""
        X_WB:
          matrix:
            - [0.9559852259063073, -0.2714931966165412, 0.11128203826224153, -0.12063879484694734]
            - [0.2933852308410848, 0.8790877764179525, -0.37567244732195004, 0.020261256292055628]
            - [0.004165834032983955, 0.39178581590388367, 0.9200470206915174, 0.10967435078077041]
            - [0, 0, 0, 1]
          translation_m: [-0.12063879484694734, 0.020261256292055628, 0.10967435078077041]
          quaternion_xyzw: [0.19802173415867577, 0.02763842352653225, 0.14575151660210767, 0.9689066032151625]
        diagnostics:
          dots_used: 8
          plane_rms_mm: 0.24092341819761226
          singular_value_1_mm: 100.49176601383428
          singular_value_2_mm: 100.27004156195628
          singular_value_3_mm: 0.6814343310166965
          layout_rms_mm: 0.662524942655773
          layout_max_mm: 1.0041134946382042
          above_distance_mm: 40.062426597759895
          fle_estimate_mm: 0.7650179079743039
          predicted_tre_centre_mm: 0.27047467522888824
          predicted_tre_dot_1_mm: 0.38250895398715196
  PSM2:
    X_WB:
      matrix:
        - [-0.9467678214008393, 0.30073323204926206, -0.1148486634711657, 0.11904458949979463]
        - [-0.32190027136313054, -0.8880787586354288, 0.3281711958062417, -0.0316378843539766]
        - [-0.003302674106128654, 0.34767174403704476, 0.9376105005501955, 0.12070149627251185]
        - [0, 0, 0, 1]
      translation_m: [0.11904458949979463, -0.0316378843539766, 0.12070149627251185]
      quaternion_xyzw: [0.030415607360341858, -0.17398172476959678, -0.9711407056377649, 0.16028406074367424]
    method: rigidcal
    by_method:
      rigidcal:
        usable: true
        reason: ""
        X_WB:
          matrix:
            - [-0.9467678214008393, 0.30073323204926206, -0.1148486634711657, 0.11904458949979463]
            - [-0.32190027136313054, -0.8880787586354288, 0.3281711958062417, -0.0316378843539766]
            - [-0.003302674106128654, 0.34767174403704476, 0.9376105005501955, 0.12070149627251185]
            - [0, 0, 0, 1]
          translation_m: [0.11904458949979463, -0.0316378843539766, 0.12070149627251185]
          quaternion_xyzw: [0.030415607360341858, -0.17398172476959678, -0.9711407056377649, 0.16028406074367424]
        diagnostics:
          dots_used: 8
          plane_rms_mm: 0.2740299504332303
          singular_value_1_mm: 100.48617817254913
          singular_value_2_mm: 99.75095022313394
          singular_value_3_mm: 0.7750737447982027
          layout_rms_mm: 0.8383598724015425
          layout_max_mm: 1.0638049105755387
          above_distance_mm: 40.93003095752911
          fle_estimate_mm: 0.6589290918468417
          predicted_tre_centre_mm: 0.23296661458299758
          predicted_tre_dot_1_mm: 0.46593322916599517
      rigidcal_procrustes:
        usable: true
        reason: ""
        X_WB:
          matrix:
            - [-0.9427448179276451, 0.31161330402106746, -0.11886697197979054, 0.11942422471798128]
            - [-0.3334983337348392, -0.8843472597821621, 0.32666310705659074, -0.03018355970085674]
            - [-0.0033271108572389056, 0.34760188847711065, 0.937636314068781, 0.1206989166988972]
            - [0, 0, 0, 1]
          translation_m: [0.11942422471798128, -0.03018355970085674, 0.1206989166988972]
          quaternion_xyzw: [0.03148860026158731, -0.17375359282379, -0.9701454004141065, 0.16624096694179574]
        diagnostics:
          dots_used: 8
          plane_rms_mm: 0.2740299504332303
          singular_value_1_mm: 100.48617817254913
          singular_value_2_mm: 99.75095022313394
          singular_value_3_mm: 0.7750737447982027
          layout_rms_mm: 0.5706493328319745
          layout_max_mm: 0.811050483255282
          above_distance_mm: 40.93003095752911
          fle_estimate_mm: 0.6589290918468417
          predicted_tre_centre_mm: 0.23296661458299758
          predicted_tre_dot_1_mm: 0.32946454592342084
  ECM:
    X_WB:
      matrix:
        - [0.995311824625146, -0.09671514937803737, 0.0007427261589007592, 0.010239496861742707]
        - [0.09671754853447259, 0.9953013136323449, -0.004583763433094977, -0.021274833348600225]
        - [-0.0002959169564776652, 0.004634108599565092, 0.999989218677203, 0.22995365590234393]
        - [0, 0, 0, 1]
      translation_m: [0.010239496861742707, -0.021274833348600225, 0.22995365590234393]
      quaternion_xyzw: [0.002307179858513984, 0.00025996634228537765, 0.04841508137892598, 0.9988246038387688]
    method: rigidcal
    by_method:
      rigidcal:
        usable: true
        reason: ""
        X_WB:
          matrix:
            - [0.995311824625146, -0.09671514937803737, 0.0007427261589007592, 0.010239496861742707]
            - [0.09671754853447259, 0.9953013136323449, -0.004583763433094977, -0.021274833348600225]
            - [-0.0002959169564776652, 0.004634108599565092, 0.999989218677203, 0.22995365590234393]
            - [0, 0, 0, 1]
          translation_m: [0.010239496861742707, -0.021274833348600225, 0.22995365590234393]
          quaternion_xyzw: [0.002307179858513984, 0.00025996634228537765, 0.04841508137892598, 0.9988246038387688]
        diagnostics:
          dots_used: 8
          plane_rms_mm: 0.28936047188980984
          singular_value_1_mm: 100.38470071674993
          singular_value_2_mm: 100.16035798789883
          singular_value_3_mm: 0.8184350075224958
          layout_rms_mm: 0.6656888534624109
          layout_max_mm: 0.8610652433875152
          above_distance_mm: 40.17855471296592
          fle_estimate_mm: 0.761400131664709
          predicted_tre_centre_mm: 0.2691955981482229
          predicted_tre_dot_1_mm: 0.5383911962964458
      rigidcal_procrustes:
        usable: true
        reason: ""
        X_WB:
          matrix:
            - [0.9951337248021085, -0.09853034957985701, 0.0007999832194439626, 0.010289532606921718]
            - [0.09853299341710992, 0.995123250032544, -0.0045789139465276995, -0.021255317624182396]
            - [-0.0003449199094571175, 0.004635456432451707, 0.9999891967286041, 0.22995322716646555]
            - [0, 0, 0, 1]
          translation_m: [0.010289532606921718, -0.021255317624182396, 0.22995322716646555]
          quaternion_xyzw: [0.0023064063475731547, 0.00028657539639146714, 0.04932601213850187, 0.9987800272786866]
        diagnostics:
          dots_used: 8
          plane_rms_mm: 0.28936047188980984
          singular_value_1_mm: 100.38470071674993
          singular_value_2_mm: 100.16035798789883
          singular_value_3_mm: 0.8184350075224958
          layout_rms_mm: 0.6593918564664543
          layout_max_mm: 0.8597955590014874
          above_distance_mm: 40.17855471296592
          fle_estimate_mm: 0.761400131664709
          predicted_tre_centre_mm: 0.2691955981482229
          predicted_tre_dot_1_mm: 0.3807000658323545
camera:
  X_WC:
    matrix:
      - [0.9950401657601723, 0.09937122746407272, -0.004519698690421461, 0.03477813533293599]
      - [0.09946954259791382, -0.9935402625796079, 0.05462194365459376, -0.01851513699163535]
      - [0.0009373469637683509, -0.05480060022962638, -0.9984968781098628, 0.3209389601401344]
      - [0, 0, 0, 1]
    translation_m: [0.03477813533293599, -0.01851513699163535, 0.3209389601401344]
    quaternion_xyzw: [-0.998383356538164, -0.04979068630296866, 0.000897038122479001, 0.027399931891802672]
  method: rigidcal
  by_method:
    rigidcal:
      usable: true
      reason: ""
      X_WC:
        matrix:
          - [0.9950401657601723, 0.09937122746407272, -0.004519698690421461, 0.03477813533293599]
          - [0.09946954259791382, -0.9935402625796079, 0.05462194365459376, -0.01851513699163535]
          - [0.0009373469637683509, -0.05480060022962638, -0.9984968781098628, 0.3209389601401344]
          - [0, 0, 0, 1]
        translation_m: [0.03477813533293599, -0.01851513699163535, 0.3209389601401344]
        quaternion_xyzw: [-0.998383356538164, -0.04979068630296866, 0.000897038122479001, 0.027399931891802672]
      diagnostics:
        dots_used: 8
        plane_rms_mm: 5.6260985286228723e-14
        singular_value_1_mm: 100
        singular_value_2_mm: 99.99999999999997
        singular_value_3_mm: 1.591300968485156e-13
        layout_rms_mm: 2.4644787427542623e-14
        layout_max_mm: 5.887846720064156e-14
        above_distance_mm: 29.999999999999954
        marker_pose_source: "captures.csv marker columns"
hand_eye:
  rigidcal:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9999941059645097, 0.003084035791033072, 0.0015088934624765793, 0.02437604191061868]
        - [-0.0030057493504334915, 0.9987749836908482, -0.04939126870398459, -0.0008699328438770589]
        - [-0.0016593694838238928, 0.04938644223454924, 0.9987783667142232, -0.15159102466232657]
        - [0, 0, 0, 1]
      translation_m: [0.02437604191061868, -0.0008699328438770589, -0.15159102466232657]
      quaternion_xyzw: [0.02470200173791243, 0.0007923086702664935, -0.001522913233347025, 0.9996933850398307]
    diagnostics:
      captures_used: 1
      arm_method: "rigidcal"
      camera_method: "rigidcal"
  rigidcal_procrustes:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.999997825361362, 0.001265306266361803, 0.0016577914820863373, 0.02432052079789762]
        - [-0.0011818881028821835, 0.99877894729488, -0.04938843570151931, -0.0008105215365374133]
        - [-0.0017182587284915527, 0.04938636897548908, 0.9987782707620142, -0.15159294127400405]
        - [0, 0, 0, 1]
      translation_m: [0.02432052079789762, -0.0008105215365374133, -0.15159294127400405]
      quaternion_xyzw: [0.024701251509126103, 0.0008442706177108113, -0.000611985655695085, 0.999694333711342]
    diagnostics:
      captures_used: 1
      arm_method: "rigidcal_procrustes"
      camera_method: "rigidcal"
  tsai:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9999838958313219, 0.003558699770620862, 0.0044208295551040645, 0.018744231457663837]
        - [-0.0031622909632939584, 0.9962339424615707, -0.0866483225650709, 0.007531364204200856]
        - [-0.004712535822268951, 0.08663294721651622, 0.9962291525862434, -0.1496511852996171]
        - [0, 0, 0, 1]
      translation_m: [0.018744231457663837, 0.007531364204200856, -0.1496511852996171]
      quaternion_xyzw: [0.04336127530270618, 0.0022855001643724035, -0.0016818362993735701, 0.9990554277515258]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: 1.6107966371123492
      rotation_residual_deg: 0.7211092211089882
      translation_residual_mm: 4.554058812454548
  opencv_tsai:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9999838958313215, 0.003558699770620874, 0.004420829555104047, 0.018598377744624937]
        - [-0.0031622909632939475, 0.9962339424615699, -0.08664832256507088, 0.007967395697953024]
        - [-0.004712535822268936, 0.08663294721651621, 0.9962291525862431, -0.14972011333922258]
        - [0, 0, 0, 1]
      translation_m: [0.018598377744624937, 0.007967395697953024, -0.14972011333922258]
      quaternion_xyzw: [0.04336127530270617, 0.0022855001643723957, -0.0016818362993735708, 0.9990554277515256]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.7211092211089885
      translation_residual_mm: 4.554755919442443
  opencv_park:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9999840702395993, 0.0035353915415012593, 0.004400031101165269, 0.01859999760170425]
        - [-0.003140874702473734, 0.9962340599152839, -0.08664775110072137, 0.007967699471974357]
        - [-0.004689794573998207, 0.08663255087643218, 0.9962292943672636, -0.1497195130309044]
        - [0, 0, 0, 1]
      translation_m: [0.01859999760170425, 0.007967699471974357, -0.1497195130309044]
      quaternion_xyzw: [0.04336103076799393, 0.0022746048239714596, -0.0016706445147959589, 0.9990554820081499]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.7211093560270201
      translation_residual_mm: 4.5549111057900005
  opencv_horaud:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9999839061621684, 0.0035393226028462075, 0.004434028886325156, 0.01859776011968183]
        - [-0.003141625616220171, 0.9962300207206052, -0.08669415207215642, 0.007970899015405711]
        - [-0.004724151261263041, 0.08667882677179967, 0.9962251067827618, -0.14972057119184795]
        - [0, 0, 0, 1]
      translation_m: [0.01859776011968183, 0.007970899015405711, -0.14972057119184795]
      quaternion_xyzw: [0.043384267479126055, 0.002291712006071005, -0.0016718178719824827, 0.9990544321589209]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.721108926343487
      translation_residual_mm: 4.554560591496641
  opencv_andreff:
    usable: false
    reason: "OpenCV failed: OpenCV(4.6.0) ./modules/calib3d/src/calibration_handeye.cpp:524: error: (-7:Iterations do not converge) Rotation normalization issue: determinant(R) is null in function 'normalizeRotation'"
    diagnostics:
      captures_used: 0
      pairs_used: 0
      rotation_condition: .nan
      rotation_residual_deg: .nan
      translation_residual_mm: .nan
  opencv_daniilidis:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9999835007406045, 0.0036202453131356466, 0.00446005273938824, 0.020649529931009877]
        - [-0.0032196818746543046, 0.9962241762198746, -0.0867584253179959, 0.005853686669924553]
        - [-0.004757299148826748, 0.08674263391726682, 0.9962193952969916, -0.14949389476415903]
        - [0, 0, 0, 1]
      translation_m: [0.020649529931009877, 0.005853686669924553, -0.14949389476415903]
      quaternion_xyzw: [0.04341638292090419, 0.002306522397381001, -0.0017116027950787064, 0.9990529355666633]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.7211104957882362
      translation_residual_mm: 4.572384707339198
  opencv_shah:
    usable: true
    reason: ""
    X_KC:
      matrix:
        - [0.9999839284598502, 0.003538842643156445, 0.004429380854150622, 0.021206834150595287]
        - [-0.0031415728863951747, 0.9962304348043269, -0.0866893954839961, 0.005570087025863395]
        - [-0.004719464143692009, 0.08667408702910054, 0.9962255413789938, -0.14961176229267734]
        - [0, 0, 0, 1]
      translation_m: [0.021206834150595287, 0.005570087025863395, -0.14961176229267734]
      quaternion_xyzw: [0.04338188641740423, 0.0022893757600702487, -0.001671684391216462, 0.9990545411341629]
    diagnostics:
      captures_used: 5
      pairs_used: 10
      rotation_condition: .nan
      rotation_residual_deg: 0.7211089321515571
      translation_residual_mm: 4.584846085672171
  opencv_li:
    usable: false
    reason: "OpenCV failed: OpenCV(4.6.0) ./modules/calib3d/src/calibration_handeye.cpp:524: error: (-7:Iterations do not converge) Rotation normalization issue: determinant(R) is null in function 'normalizeRotation'"
    diagnostics:
      captures_used: 0
      pairs_used: 0
      rotation_condition: .nan
      rotation_residual_deg: .nan
      translation_residual_mm: .nan
