"""The interactive 9830A: the batch runs' ``Machine``, attended from a terminal.

``session.Session`` runs the machine in a worker thread behind a ``LiveKeyboard``
(``live_keyboard``): the machine asks the keyboard for the next action exactly as it
asks a keyboard script in a batch run, and the terminal (``app``) hands the keys over
and records them as a keyboard script that ``hp9830 run --at-keyboard`` replays.
``screen`` draws the display line and the printer paper, ``plot_view`` keeps the plot
as a PNG, ``function_keys`` holds the f0-f9 definitions; ``cli`` is ``hp9830 console``.
"""
