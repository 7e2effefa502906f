id: syn-3289
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+kick_r+hands_on_hips+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: kick_r
  left_arm_pose: hands_on_hips
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.09703925649168779, volume: 0.06762708068970665,
  height: 0.7209892200380469}
- {id: 1, label: LEG_B, length: 0.22315035205790254, volume: 0.22505038441442113,
  height: 0.41114457831325296}
- {id: 2, label: BODY, length: 0.07232756313908133, volume: 0.12980518026423826, height: 0.6626506024096387}
- {id: 3, label: ARM_A, length: 0.027231564653660972, volume: 0.054863029036351416,
  height: 0.7718875502008031}
- {id: 4, label: UNLABELED, length: 0.010198857192576427, volume: 0.0030603866537284464,
  height: 0.570281124497992}
- {id: 5, label: HEAD_UPARM, length: 0.08254719059570254, volume: 0.13876240949466298,
  height: 0.9031419796834397}
- {id: 6, label: ARM_A, length: 0.22765958219569396, volume: 0.16988878107038888,
  height: 0.7334980949438783}
- {id: 7, label: LEG_A, length: 0.25984563367369445, volume: 0.21094274837650218,
  height: 0.2618164967562558}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [4, 7]
- [5, 6]
- [6, 7]
