# Golden values for the analysis of replicated rows, computed by R's lm() and anova(): an L9 with
# three replicates per row of a response curved in C (so that a linear model has a lack of fit),
# plus an offset per replicate (a block: its trials share a seed) and seeded noise. Run from this folder:  Rscript make_replicates_golden.R
# (writes replicates.csv, the observations, and replicates_golden.csv, the reference values).

l9 <- rbind(c(0, 0, 0, 0), c(0, 1, 1, 1), c(0, 2, 2, 2), c(1, 0, 1, 2), c(1, 1, 2, 0),
            c(1, 2, 0, 1), c(2, 0, 2, 1), c(2, 1, 0, 2), c(2, 2, 1, 0))
levels <- list(A = c(1, 2, 3), B = c(10, 20, 30), C = c(5, 6, 7), D = c(0.1, 0.2, 0.3))
set.seed(20261225)
d <- data.frame(row = integer(), replicate = integer(), A = numeric(), B = numeric(), C = numeric(), D = numeric())
for (replicate in 1:3) {
  for (r in 1:9) {
    d[nrow(d) + 1, ] <- list(r - 1, replicate, levels$A[l9[r, 1] + 1], levels$B[l9[r, 2] + 1], levels$C[l9[r, 3] + 1],
                             levels$D[l9[r, 4] + 1])
  }
}
offset <- c(0.9, -0.4, -0.5)
d$y <- signif(2 + 0.8 * d$A + 0.05 * d$B + 0.6 * (d$C - 6)^2 + offset[d$replicate] + rnorm(nrow(d), sd = 0.3), 10)
write.csv(d, "replicates.csv", row.names = FALSE, quote = FALSE)

out <- data.frame(name = character(), value = character(), stringsAsFactors = FALSE)
add <- function(name, value) out[nrow(out) + 1, ] <<- list(name, sprintf("%.17g", value))

# The pure error: the residual of a model with one mean per row and one offset per replicate.
per_row <- lm(y ~ factor(row) + factor(replicate), data = d)
add("pure_error_ss", deviance(per_row))
add("pure_error_dof", df.residual(per_row))
add("between_replicates_ss", anova(per_row)["factor(replicate)", "Sum Sq"])
add("within_rows_ss", deviance(lm(y ~ factor(row), data = d)))

# Every observation: the lack of fit is the model's residual (with the replicates' offsets) beyond
# the pure error.
observations <- lm(y ~ A + B + C + D, data = d)
lof <- anova(lm(y ~ A + B + C + D + factor(replicate), data = d), per_row)
add("observations_error_ss", deviance(observations))
add("lack_of_fit_ss", lof$`Sum of Sq`[2])
add("lack_of_fit_dof", lof$Df[2])
add("lack_of_fit_f", lof$F[2])
add("lack_of_fit_p", lof$`Pr(>F)`[2])

# The row means: sequential SS of each term, the residual, the coefficients.
means <- aggregate(y ~ row + A + B + C + D, data = d, FUN = mean)
on_means <- lm(y ~ A + B + C + D, data = means)
table <- anova(on_means)
for (term in c("A", "B", "C", "D")) add(paste0("means_seq_ss_", term), table[term, "Sum Sq"])
add("means_error_ss", deviance(on_means))
add("means_error_dof", df.residual(on_means))
for (term in names(coef(on_means))) add(paste0("means_coefficient_", term), coef(on_means)[[term]])
write.csv(out, "replicates_golden.csv", row.names = FALSE, quote = FALSE)
