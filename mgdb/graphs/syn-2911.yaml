id: syn-2911
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+walk_r+hands_on_hips+rest
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: walk_r
  left_arm_pose: hands_on_hips
  right_arm_pose: rest
nodes:
- {id: 0, label: UNLABELED, length: 0.021148048702585406, volume: 0.0009552112078115051,
  height: 0.6306584362139918}
- {id: 1, label: ARM_B, length: 0.1578489447861738, volume: 0.09308002547229888, height: 0.7661941777168115}
- {id: 2, label: LEG_B, length: 0.2471433486199096, volume: 0.26204627467628955, height: 0.2816555872111427}
- {id: 3, label: HEAD, length: 0.07466275312913334, volume: 0.11218424962852898, height: 0.9005083514887436}
- {id: 4, label: BODY, length: 0.06279473594771028, volume: 0.16599448100191042, height: 0.6916323731138547}
- {id: 5, label: ARM_A, length: 0.19603739700894116, volume: 0.14837614094672044,
  height: 0.7469691914136359}
- {id: 6, label: LOWBODY, length: 0.016495806161776917, volume: 0.019847166206750158,
  height: 0.5802469135802469}
- {id: 7, label: LEG_A, length: 0.2238689656437695, volume: 0.19751645085969008, height: 0.2779567006620147}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]
