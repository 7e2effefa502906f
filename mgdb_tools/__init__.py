"""mgdb_tools: author, review and maintain a Model Graph Database (MGDB).

The command line is ``mgdb`` (:mod:`mgdb_tools.cli`); the on-disk format is
:mod:`volcap.mgdb.database`. Modules: :mod:`~mgdb_tools.queue` (graphs awaiting labels),
:mod:`~mgdb_tools.review` (the Textual review app and its decision journal),
:mod:`~volcap.mgdb.lock` (the database lock), :mod:`~mgdb_tools.textview`
(graphs as text and PNG).
"""
