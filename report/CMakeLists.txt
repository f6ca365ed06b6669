# The report's test (ctest -L report): the same Makefile.paper that builds report/report.pdf,
# run at a small seed count into temporary folders with the binary of this build tree, then
# the PDF checked with pdftotext (tests/report_test.sh). Needs the report profile of
# scripts/install-deps.sh (gnuplot, pdflatex, poppler-utils); `make -f Makefile.paper test`
# installs it.
add_test(NAME report_pdf_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/report_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(report_pdf_test PROPERTIES LABELS report TIMEOUT 900)
