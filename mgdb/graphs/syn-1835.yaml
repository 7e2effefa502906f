id: syn-1835
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+squat
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: squat
nodes:
- {id: 0, label: LEG_A, length: 0.15449817561232643, volume: 0.12351672060409924,
  height: 0.20731909256499423}
- {id: 1, label: LOWBODY, length: 0.07169462166919127, volume: 0.057083782811938155,
  height: 0.48465741908364857}
- {id: 2, label: LEG_B, length: 0.03941827462698272, volume: 0.11380798274002157,
  height: 0.439207650273224}
- {id: 3, label: ARM_B, length: 0.1683820679295816, volume: 0.10679611650485438, height: 0.7390710382513661}
- {id: 4, label: UNLABELED, length: 0.011783451219076988, volume: 0.004404890327220424,
  height: 0.4918032786885246}
- {id: 5, label: BODY, length: 0.05207515111213619, volume: 0.10553757641136281, height: 0.6078184110970996}
- {id: 6, label: HEAD, length: 0.0713722826784215, volume: 0.11138079827400217, height: 0.8678881388621025}
- {id: 7, label: LOWBODY, length: 0.07169462166919127, volume: 0.04953254225098885,
  height: 0.48465741908364857}
- {id: 8, label: LEG_A, length: 0.03941827462698272, volume: 0.1025710176195613, height: 0.439207650273224}
- {id: 9, label: ARM_A, length: 0.16838206792958157, volume: 0.10221143473570658,
  height: 0.7390710382513661}
- {id: 10, label: LEG_B, length: 0.1512810109265277, volume: 0.1231571377202445, height: 0.20170363227258115}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 7]
- [2, 4]
- [2, 8]
- [3, 5]
- [3, 6]
- [3, 9]
- [4, 5]
- [4, 7]
- [4, 8]
- [5, 6]
- [5, 7]
- [5, 9]
- [6, 9]
- [7, 8]
- [7, 10]
- [8, 10]
