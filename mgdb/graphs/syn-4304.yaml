id: syn-4304
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_08:210
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_08.bvh
  frame: 210
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.08573248469607801, volume: 0.1522509515684473,
  height: 0.9322617680826635}
- {id: 1, label: ARM_A, length: 0.10066091367308544, volume: 0.06496915605722536,
  height: 0.7708516242317821}
- {id: 2, label: BODY, length: 0.023946611265734986, volume: 0.018637616485103033,
  height: 0.8345771144278605}
- {id: 3, label: ARM_B, length: 0.18920445306514533, volume: 0.11838823992649955,
  height: 0.7435237605078058}
- {id: 4, label: LOWBODY, length: 0.10511773417644403, volume: 0.27982674891718073,
  height: 0.6940298507462686}
- {id: 5, label: LEG_B, length: 0.24436856008072474, volume: 0.18690116813230082,
  height: 0.29156847342236186}
- {id: 6, label: LEG_A, length: 0.2509692430427875, volume: 0.17902611891324322, height: 0.2641554134091447}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
