id: syn-4669
topology: HEAD_BODY_UPARMS+LEG*2+LOWARM*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:465
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 465
nodes:
- {id: 0, label: LOWARM_B, length: 0.15640239891112162, volume: 0.09147531142128172,
  height: 0.5954235637779941}
- {id: 1, label: LEG_B, length: 0.258083372969475, volume: 0.20756416028815852, height: 0.2727022564667033}
- {id: 2, label: HEAD_BODY_UPARMS, length: 0.18243248884128146, volume: 0.3659012456851269,
  height: 0.8037974683544303}
- {id: 3, label: LEG_A, length: 0.275947029514051, volume: 0.21897043373855624, height: 0.26905467277134393}
- {id: 4, label: UNLABELED, length: 0.012957075605727453, volume: 0.00885487017859823,
  height: 0.5696202531645569}
- {id: 5, label: UNLABELED, length: 0.014413093751037621, volume: 0.006003301815998801,
  height: 0.5949367088607594}
- {id: 6, label: LOWARM_A, length: 0.09976454040730601, volume: 0.10123067687227975,
  height: 0.6146272855133615}
edges:
- [0, 4]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [4, 5]
- [5, 6]
