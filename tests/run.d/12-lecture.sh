# 12 every slide the READMEs and lessons name is in the lecture
# The "quoted" slide titles and words of the stage READMEs' Slide sections,
# the exercise READMEs, the lesson headers and stages/stages.txt occur in
# the lecture's text (LECTURE_DIR, default ../shared/lecture; skipped and
# said when absent): tests/slide-titles.
sub_test "slide titles" tests/slide-titles
