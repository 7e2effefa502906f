id: syn-3443
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: UNLABELED, length: 0.030397452912062157, volume: 0.004163042127500931,
  height: 0.8643761301989148}
- {id: 1, label: ARM_B, length: 0.155885297474393, volume: 0.09997514601714921, height: 0.859608745684695}
- {id: 2, label: UNLABELED, length: 0.01859487053478585, volume: 0.0004970796570150365,
  height: 0.8639240506329112}
- {id: 3, label: BODY, length: 0.05858364314743332, volume: 0.12141170622592268, height: 0.6969696969696969}
- {id: 4, label: HEAD, length: 0.08315686286461293, volume: 0.1392444389213371, height: 0.8917018284106891}
- {id: 5, label: ARM_A, length: 0.155885297474393, volume: 0.10562942711569526, height: 0.8596087456846948}
- {id: 6, label: BODY_LEGS, length: 0.2647021236289987, volume: 0.3314278613147756,
  height: 0.30846895720313444}
- {id: 7, label: LEG_A, length: 0.18259061548164596, volume: 0.19386106623586422,
  height: 0.47024206084832326}
- {id: 8, label: UNLABELED, length: 0.01859487053478586, volume: 0.0007456194855225548,
  height: 0.8639240506329112}
- {id: 9, label: UNLABELED, length: 0.03160896594688912, volume: 0.0030446128992170983,
  height: 0.860759493670886}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [3, 7]
- [4, 5]
- [5, 8]
- [5, 9]
- [6, 7]
- [8, 9]
