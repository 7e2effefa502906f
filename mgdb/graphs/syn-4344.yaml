id: syn-4344
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:1080
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 1080
nodes:
- {id: 0, label: ARM_A, length: 0.18650438441495173, volume: 0.09492132531661764,
  height: 0.7550675675675677}
- {id: 1, label: BODY_LEGS, length: 0.271040757293686, volume: 0.11334271459639249,
  height: 0.12984723854289074}
- {id: 2, label: LEG_A, length: 0.05963915289961126, volume: 0.055520020468210314,
  height: 0.3445945945945946}
- {id: 3, label: BODY_LEGS, length: 0.1747062805963345, volume: 0.3992580273762313,
  height: 0.5945945945945946}
- {id: 4, label: BODY, length: 0.03191701517266087, volume: 0.04810029423052322, height: 0.8175675675675675}
- {id: 5, label: HEAD_UPARM, length: 0.07518634803583729, volume: 0.13022898810285277,
  height: 0.9256756756756757}
- {id: 6, label: UNLABELED, length: 0.030170216702670852, volume: 0.00716387360880133,
  height: 0.2702702702702703}
- {id: 7, label: ARM_B, length: 0.10838807489359756, volume: 0.08686196750671614,
  height: 0.6936936936936937}
- {id: 8, label: LEG_B, length: 0.06244776999064983, volume: 0.06460278879365486,
  height: 0.33783783783783783}
edges:
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 6]
- [1, 8]
- [2, 3]
- [2, 6]
- [2, 8]
- [3, 4]
- [3, 7]
- [3, 8]
- [4, 5]
- [4, 7]
- [6, 8]
