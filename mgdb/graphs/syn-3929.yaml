id: syn-3929
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2640
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2640
nodes:
- {id: 0, label: BODY_LEGS, length: 0.13522719528899355, volume: 0.39015701279852216,
  height: 0.6685906685906686}
- {id: 1, label: LEG_B, length: 0.18705152885792367, volume: 0.14447816334608787,
  height: 0.2698412698412699}
- {id: 2, label: LEG_A, length: 0.21434762998028398, volume: 0.1297004881910542, height: 0.22737022737022738}
- {id: 3, label: BODY, length: 0.018385979885959004, volume: 0.028631745612877686,
  height: 0.8236331569664902}
- {id: 4, label: ARM_A, length: 0.20620490709041725, volume: 0.10990895896556273,
  height: 0.7444284110950777}
- {id: 5, label: ARM_B, length: 0.15567877710520459, volume: 0.0829924792188943, height: 0.772063492063492}
- {id: 6, label: HEAD, length: 0.08310398179121783, volume: 0.1141311518670009, height: 0.908994708994709}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
