id: syn-0619
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+squat
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.20059829433582899, volume: 0.1433710174717369, height: 0.6677985285795134}
- {id: 1, label: LEG_B, length: 0.19814429494034888, volume: 0.18941418293936277,
  height: 0.24045407636738908}
- {id: 2, label: LOWARM_B, length: 0.020097608177562697, volume: 0.033093525179856115,
  height: 0.4444444444444444}
- {id: 3, label: BODY, length: 0.07773033947450911, volume: 0.17153134635149023, height: 0.5968810916179338}
- {id: 4, label: HEAD, length: 0.08227100011422833, volume: 0.10585817060637202, height: 0.8760233918128657}
- {id: 5, label: LOWARM_A, length: 0.02581440450863762, volume: 0.03494347379239465,
  height: 0.45029239766081874}
- {id: 6, label: ARM_A, length: 0.20059829433582899, volume: 0.1359712230215827, height: 0.6677985285795133}
- {id: 7, label: LEG_A, length: 0.19474576411305541, volume: 0.18581706063720452,
  height: 0.24045407636738908}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]
