id: syn-4154
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:420
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 420
nodes:
- {id: 0, label: ARM_B, length: 0.1909799250457032, volume: 0.08828923238145141, height: 0.7643797643797642}
- {id: 1, label: LOWBODY, length: 0.1339787943228839, volume: 0.3463452973539429,
  height: 0.583511396011396}
- {id: 2, label: BODY, length: 0.015780768819709665, volume: 0.011134398742467909,
  height: 0.7535612535612535}
- {id: 3, label: HEAD, length: 0.07092778984586111, volume: 0.11383285302593661, height: 0.846153846153846}
- {id: 4, label: LEG_B, length: 0.20660683179510692, volume: 0.1659680377259628, height: 0.20107962213225364}
- {id: 5, label: LEG_A, length: 0.20346066790319198, volume: 0.16989782551742205,
  height: 0.22930402930402927}
- {id: 6, label: ARM_A, length: 0.17826522226754332, volume: 0.10453235525281634,
  height: 0.8724053724053722}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 6]
- [4, 5]
