id: syn-3035
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1694975986819213, volume: 0.10150661999695633, height: 0.8188705234159779}
- {id: 1, label: LEG_B, length: 0.2606241173316608, volume: 0.254603561101811, height: 0.21826599326599325}
- {id: 2, label: BODY, length: 0.08194116187409366, volume: 0.18817531578146401, height: 0.5456773618538324}
- {id: 3, label: HEAD, length: 0.08363794735161009, volume: 0.11817075026632173, height: 0.7493315508021389}
- {id: 4, label: ARM_A, length: 0.16988985196755887, volume: 0.10333282605387309,
  height: 0.8188705234159779}
- {id: 5, label: LEG_A, length: 0.23440932279315518, volume: 0.2342109267995739, height: 0.2273550724637682}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
