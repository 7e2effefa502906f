id: syn-1671
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_l+hands_on_hips+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_l
  left_arm_pose: hands_on_hips
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.18036112787182457, volume: 0.09578492299378547,
  height: 0.8548387096774193}
- {id: 1, label: LEG_B, length: 0.25484758977413907, volume: 0.26438800324236694,
  height: 0.26018099547511314}
- {id: 2, label: BODY, length: 0.07267601390777575, volume: 0.17630370170224263, height: 0.6730769230769231}
- {id: 3, label: UNLABELED, length: 0.015784358239470813, volume: 0.008376114563631453,
  height: 0.7834757834757834}
- {id: 4, label: LOWBODY, length: 0.018090688824055783, volume: 0.017022426371251016,
  height: 0.564102564102564}
- {id: 5, label: HEAD, length: 0.07872435937575616, volume: 0.10713320724128614, height: 0.9033119658119658}
- {id: 6, label: ARM_A, length: 0.18681075947301393, volume: 0.13807079167792488,
  height: 0.719284188034188}
- {id: 7, label: LEG_A, length: 0.19270510253396403, volume: 0.1929208322075115, height: 0.46086369770580293}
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
