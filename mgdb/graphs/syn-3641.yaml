id: syn-3641
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+walk_l+kick_r+squat
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: walk_l
  left_arm_pose: kick_r
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.18716504929879652, volume: 0.10765318479050617,
  height: 0.8902235568902236}
- {id: 1, label: LEG_B, length: 0.20948650649853978, volume: 0.24049406635989343,
  height: 0.27858293075684387}
- {id: 2, label: BODY, length: 0.0715213594312542, volume: 0.1743763623153306, height: 0.655047204066812}
- {id: 3, label: HEAD, length: 0.08706214690061571, volume: 0.12369823201743765, height: 0.8882391163092918}
- {id: 4, label: LEG_A, length: 0.22568309860598518, volume: 0.2409784451441027, height: 0.2505446623093681}
- {id: 5, label: ARM_A, length: 0.18059525307739474, volume: 0.110680552191814, height: 0.792459125792459}
- {id: 6, label: UNLABELED, length: 0.017985766702466266, volume: 0.0007265681763138775,
  height: 0.7191358024691358}
- {id: 7, label: UNLABELED, length: 0.020500819484947728, volume: 0.0013925890046015985,
  height: 0.7111111111111111}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [5, 6]
- [5, 7]
- [6, 7]
