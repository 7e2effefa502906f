id: syn-0992
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.18332294262684273, volume: 0.11000627071575741,
  height: 0.8489558037882468}
- {id: 1, label: LEG_B, length: 0.2270215701444968, volume: 0.24258711815820122, height: 0.43205177007993917}
- {id: 2, label: HEAD, length: 0.09439396627753613, volume: 0.14144943115649916, height: 0.8864954432477217}
- {id: 3, label: BODY, length: 0.07037404565652643, volume: 0.15909701693093256, height: 0.6701877934272301}
- {id: 4, label: LEG_A, length: 0.24489825705356424, volume: 0.24169130162142793,
  height: 0.28325508607198735}
- {id: 5, label: ARM_A, length: 0.1799892182410336, volume: 0.10516886141718176, height: 0.8484701311316174}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
